//! What the car's test files share: the example car and edited copies of it in temporary
//! folders.
#![allow(dead_code)]

use hardpoint_car::{Car, CarFile};
use std::path::{Path, PathBuf};

pub fn example_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vulpes-r")
}

pub fn example_text(name: &str) -> String {
    std::fs::read_to_string(example_dir().join(name)).unwrap()
}

pub fn example_car() -> Car {
    Car::new(CarFile::load(example_dir().join("car.toml")).unwrap()).unwrap()
}

/// `text` with its one occurrence of `from` replaced by `to` (panics unless there is exactly
/// one, so that an edit cannot silently miss).
pub fn edit(text: &str, from: &str, to: &str) -> String {
    assert_eq!(text.matches(from).count(), 1, "{from:?} must occur once");
    text.replacen(from, to, 1)
}

/// A car in a temporary folder: `car.toml`, `front.toml` and `suspension.toml` as given.
pub struct TempCar {
    _dir: tempfile::TempDir,
    pub path: PathBuf,
}

pub fn temp_car(car: &str, front: &str, rear: &str) -> TempCar {
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in [
        ("car.toml", car),
        ("front.toml", front),
        ("suspension.toml", rear),
    ] {
        std::fs::write(dir.path().join(name), text).unwrap();
    }
    let path = dir.path().join("car.toml");
    TempCar { _dir: dir, path }
}

pub fn load(t: &TempCar) -> Car {
    Car::new(CarFile::load(&t.path).unwrap()).unwrap()
}
