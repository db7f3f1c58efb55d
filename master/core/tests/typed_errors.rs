//! The typed errors of real FMUs and real SSP files: a failing fmi2 call of the packed
//! ground_motion FMU is an [`Error::Fmu`] with the instance, the function, the status and the
//! FMU's own message; a bad SSD keeps its file and line; an FMU whose archive lacks its
//! binary names the archive. Release FMUs packed into a temporary folder (`cargo build
//! --release` first).

use cosim_master::algorithm::{Execution, RunConfig};
use cosim_master::archive::{ArchiveError, TempDir};
use cosim_master::import::Fmu;
use cosim_master::pack::{pack_one, PackOptions};
use cosim_master::system::{SystemSpec, Value};
use cosim_master::Error;
use fmi2_export::ffi::fmi2Error;
use std::io::Write;
use std::path::PathBuf;

// The workspace's FMU list, which the `cosim` binary owns.
#[path = "../../cli/src/fmus.rs"]
mod fmus;
use fmus::FMUS as REGISTRY;

fn packed(dir: &TempDir, id: &str) -> PathBuf {
    let o = PackOptions::new(dir.path().to_path_buf(), "release", None);
    let p = REGISTRY.iter().find(|p| p.id == id).unwrap();
    assert!(
        o.cdylib_path(p).is_file(),
        "run `cargo build --release` first"
    );
    pack_one(p, &o).expect("pack + validate")
}

#[test]
fn a_failing_fmu_call_keeps_instance_function_status_and_message() {
    let dir = TempDir::new("typed-errors").unwrap();
    let mut s = SystemSpec::new("errors");
    s.component("gm", packed(&dir, "ground_motion"));
    s.param("gm", "record", Value::String("missing.txt".into()));
    s.experiment.stop = Some(0.02);
    s.experiment.step = Some(0.01);
    let cfg = RunConfig::from_spec(&s).unwrap();
    let e = Execution::new(&s, cfg)
        .and_then(|ex| ex.run(&["gm.ag"], &mut []))
        .unwrap_err();
    assert!(matches!(e, Error::Context { .. }), "{e:?}");
    let f = e.fmu().expect("an FMU call failed");
    assert_eq!(f.instance, "gm");
    assert!(f.function.starts_with("fmi2"), "{f:?}");
    assert_eq!(f.status, fmi2Error);
    let m = f.last_message.as_deref().expect("the FMU logged why");
    assert!(m.contains("missing.txt"), "{m}");
    assert!(
        e.to_string()
            .starts_with("initialisation: gm: cannot read record \"missing.txt\""),
        "{e}"
    );
}

#[test]
fn ssd_errors_keep_file_and_line() {
    let dir = TempDir::new("typed-errors-ssd").unwrap();
    let ssd = dir.path().join("SystemStructure.ssd");
    std::fs::write(
        &ssd,
        "<?xml version=\"1.0\"?>\n<ssd:SystemStructureDescription version=\"1.0\" name=\"s\" \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\">\n  \
         <ssd:System name=\"s\">\n    <ssd:Elements>\n      <ssd:System name=\"inner\"/>\n    \
         </ssd:Elements>\n  </ssd:System>\n</ssd:SystemStructureDescription>\n",
    )
    .unwrap();
    let e: Error = cosim_master::ssp::read(&ssd).err().expect("refused").into();
    assert_eq!(e.file(), Some(ssd.as_path()));
    assert_eq!(e.line(), Some(5));
    assert!(e.to_string().contains("nested systems"), "{e}");
}

#[test]
fn an_archive_without_its_binary_names_the_archive_and_the_entry() {
    let dir = TempDir::new("typed-errors-zip").unwrap();
    let good = packed(&dir, "mr_damper");
    let md = cosim_master::ssp::fmu_model_description(&good).unwrap();
    let bad = dir.path().join("no_binary.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&bad).unwrap());
    z.start_file(
        "modelDescription.xml",
        zip::write::SimpleFileOptions::default(),
    )
    .unwrap();
    let xml = std::fs::read(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../model-descriptions")
            .join(format!("{}.xml", md.model_identifier().unwrap())),
    )
    .unwrap();
    z.write_all(&xml).unwrap();
    z.finish().unwrap();
    let e = Fmu::load(&bad).err().expect("refused");
    let Error::Archive {
        source: ArchiveError::Missing { entry, .. },
        ..
    } = e.root()
    else {
        panic!("not a missing entry: {e:?}")
    };
    assert_eq!(entry, "binaries/linux64/mr_damper.so");
    assert_eq!(e.file(), Some(bad.as_path()));
    assert_eq!(
        e.to_string(),
        "the FMU has no binary binaries/linux64/mr_damper.so"
    );
}
