//! `cosim tsk`: TSK fuzzy models of the MR damper (evolved by NSGA-II).

use clap::{Args, Subcommand};

#[derive(Args)]
pub struct TskArgs {
    #[command(subcommand)]
    pub action: TskAction,
}

/// `cosim tsk ...` actions.
#[derive(Subcommand)]
pub enum TskAction {
    /// Evolve a TSK model (NSGA-II) and validate it on held-out data.
    Train(Train),
}

/// The fields of [`cosim_studies::tsk::TrainArgs`], written once: the macro declares them as
/// clap arguments of [`Train`] and converts them field by field (a field missing on either
/// side fails to compile).
macro_rules! train_args {
    ($($(#[$attr:meta])* $field:ident: $ty:ty,)*) => {
        /// The options of `cosim tsk train`.
        #[derive(Args)]
        pub struct Train {
            $($(#[$attr])* pub $field: $ty,)*
        }

        impl From<Train> for cosim_studies::tsk::TrainArgs {
            fn from(a: Train) -> Self {
                cosim_studies::tsk::TrainArgs { $($field: a.$field,)* }
            }
        }
    };
}

train_args! {
    /// inverse-numerical | forward-accel | inverse-controller | inverse-loop (the controller's
    /// inverse model trained for the closed loop: docs/tsk.md).
    #[arg(long)]
    case: String,
    /// Output folder.
    #[arg(long, default_value = "out/tsk")]
    out: std::path::PathBuf,
    /// Seed of the excitations and of the GA.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Population size.
    #[arg(long, default_value_t = 40)]
    pop: usize,
    /// Generations.
    #[arg(long, default_value_t = 60)]
    gens: usize,
    /// Fitness-evaluation threads.
    #[arg(long, default_value_t = 2)]
    threads: usize,
    /// Excitation family: narrowband | broadband (docs/tsk.md).
    #[arg(long, default_value = "narrowband")]
    excitation: String,
    /// Spacing of the acceleration-lag candidates in lag units of 5 ms (1 = thesis).
    #[arg(long, default_value_t = 8)]
    lag_step: usize,
    /// Clustering space: joint (input-output, chromosome 2m+1) | inputs (2m).
    #[arg(long, default_value = "joint")]
    clustering: String,
    /// Reject ratio of the subtractive clustering (Chiu: 0.15).
    #[arg(long, default_value_t = 0.15)]
    reject: f64,
    /// Folder of the benchmark records for the closed-loop data of inverse-loop (El Centro
    /// 1.0, Hachinohe 1.0); default: the synthetic motion.
    #[arg(long)]
    records: Option<std::path::PathBuf>,
}

/// Run a `cosim tsk` action.
pub fn run(a: TskArgs) -> Result<(), String> {
    match a.action {
        TskAction::Train(t) => cosim_studies::tsk::train_from(&t.into()),
    }
}
