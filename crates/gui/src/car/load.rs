//! A car file opened in the app: the library's car, the paths of its corner files (to edit
//! them) and what is computed once per car (the balances, the Ackermann curve).

use super::plot::AckermannCurve;
use hardpoint_car::{Car, CarFile, PitchBalance, RollBalance, is_car_file};
use std::path::{Path, PathBuf};

/// A car ready for the Car view.
#[derive(Clone, Debug)]
pub struct LoadedCar {
    /// The car file.
    pub path: PathBuf,
    /// The car.
    pub car: Car,
    /// The corner file of each wheel `[FL, FR, RL, RR]` (joined to the car file's folder, as
    /// the library reads them): a symmetric axle's one file for both its wheels.
    pub corner_paths: [PathBuf; 4],
    /// The roll balance at the reference, or why it cannot be computed.
    pub roll: Result<RollBalance, String>,
    /// The pitch balance at the reference, or why it cannot be computed.
    pub pitch: Result<PitchBalance, String>,
    /// The Ackermann curve over the steering-wheel range.
    pub curve: AckermannCurve,
}

/// Whether the file at `path` is a car file (it names a `front` corner file); `false` when it
/// cannot be read.
pub fn is_car_path(path: &Path) -> bool {
    std::fs::read_to_string(path).is_ok_and(|t| is_car_file(&t))
}

impl LoadedCar {
    /// Reads the car file at `path` and the corner files it names; the error is the library's
    /// (naming the file and key).
    pub fn load(path: &Path) -> Result<LoadedCar, String> {
        let file = CarFile::load(path).map_err(|e| e.to_string())?;
        let corner_paths = corner_paths(path)?;
        let car = Car::new(file).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(LoadedCar {
            path: path.to_path_buf(),
            roll: car.roll_balance().map_err(|e| e.to_string()),
            pitch: car.pitch_balance().map_err(|e| e.to_string()),
            curve: AckermannCurve::of(&car),
            corner_paths,
            car,
        })
    }

    /// The car's name, else its file's name.
    pub fn title(&self) -> String {
        let file = self
            .path
            .file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_default();
        match &self.car.file.name {
            Some(n) => format!("{n} ({file})"),
            None => file,
        }
    }

    /// Whether `path` is one of the car's corner files.
    pub fn uses(&self, path: &Path) -> bool {
        let canonical = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
        let path = canonical(path);
        self.corner_paths.iter().any(|c| canonical(c) == path)
    }
}

/// The corner file of each wheel `[FL, FR, RL, RR]` a car file names, joined to its folder.
/// Only called once [`CarFile::load`] has read the same file, so each axle has its one key or
/// both side keys.
fn corner_paths(path: &Path) -> Result<[PathBuf; 4], String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let table: toml::Table =
        toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let key = |key: &str| table.get(key).and_then(|v| v.as_str()).map(|f| dir.join(f));
    let axle = |axle: &str| -> Result<[PathBuf; 2], String> {
        match (
            key(axle),
            key(&format!("{axle}_left")),
            key(&format!("{axle}_right")),
        ) {
            (Some(one), None, None) => Ok([one.clone(), one]),
            (None, Some(left), Some(right)) => Ok([left, right]),
            _ => Err(format!(
                "{}: `{axle}` (or `{axle}_left` and `{axle}_right`) names no corner file",
                path.display()
            )),
        }
    };
    let [fl, fr] = axle("front")?;
    let [rl, rr] = axle("rear")?;
    Ok([fl, fr, rl, rr])
}
