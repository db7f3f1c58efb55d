//! MR damper models (thesis §2.2.2).
