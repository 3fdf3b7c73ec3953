//! The Car view: a car file ([`hardpoint_car`]) with its four corners, the rack, the roll axis
//! and the CG in 3D, sliders for the body motion, the car table and the Ackermann curve.
//!
//! Every number is the library's: the position is [`Car::position`], the balances
//! [`Car::roll_balance`] and [`Car::pitch_balance`], the curve [`Car::steering`]. The view
//! holds the body still, as the library's rig does: the wheels move and the ground moves.
//!
//! * [`load`] — the car file, its corner files and what is computed once per car;
//! * [`scene`] — the 3D picture of a position;
//! * [`table`] — the car table;
//! * [`plot`] — the Ackermann curve;
//! * [`view`] — the view's layout and sliders.
//!
//! [`Car::position`]: hardpoint_car::Car::position
//! [`Car::roll_balance`]: hardpoint_car::Car::roll_balance
//! [`Car::pitch_balance`]: hardpoint_car::Car::pitch_balance
//! [`Car::steering`]: hardpoint_car::Car::steering

pub mod load;
pub mod plot;
pub mod scene;
pub mod table;
pub mod view;

pub use load::{LoadedCar, is_car_path};

use crate::scene::{Marker, Scene};
use crate::view3d::{Camera, Preset};
use eframe::egui;
use hardpoint_car::{CarError, CarMotion, CarPosition};
use hardpoint_kinematics::Side;
use std::path::Path;

/// The open car, the motion the user has dialled in, its solved position and the 3D view.
#[derive(Debug)]
pub struct CarView {
    loaded: Option<LoadedCar>,
    motion: CarMotion,
    /// The motion `current` was solved for.
    solved: Option<CarMotion>,
    current: Option<Result<CarPosition, CarError>>,
    last_good: Option<CarPosition>,
    scene: Scene,
    camera: Camera,
    hovered: Option<Marker>,
    view_rect: Option<egui::Rect>,
    /// Whether the sliders' panel showed why the position does not assemble last frame.
    error_shown: bool,
}

impl Default for CarView {
    fn default() -> Self {
        let mut camera = Camera::default();
        camera.preset(Preset::Iso, Side::Left);
        CarView {
            loaded: None,
            motion: CarMotion::default(),
            solved: None,
            current: None,
            last_good: None,
            scene: Scene::default(),
            camera,
            hovered: None,
            view_rect: None,
            error_shown: false,
        }
    }
}

impl CarView {
    /// Reads the car file at `path` and shows it at rest (the error names the file and key).
    pub fn open(&mut self, path: &Path) -> Result<(), String> {
        let loaded = LoadedCar::load(path)?;
        *self = CarView {
            loaded: Some(loaded),
            camera: self.camera,
            ..CarView::default()
        };
        self.camera.needs_fit = true;
        self.solve();
        Ok(())
    }

    /// Reads the open car's files again (after one of its corners was saved), keeping the
    /// motion; the car stays as it was when they do not load.
    pub fn reload(&mut self) -> Result<(), String> {
        let Some(path) = self.loaded.as_ref().map(|l| l.path.clone()) else {
            return Ok(());
        };
        let loaded = LoadedCar::load(&path)?;
        self.loaded = Some(loaded);
        // Nothing of the old car stays drawn: a motion the new one cannot take shows why.
        self.solved = None;
        self.last_good = None;
        self.scene = Scene::default();
        self.solve();
        Ok(())
    }

    /// The open car, if any.
    pub fn loaded(&self) -> Option<&LoadedCar> {
        self.loaded.as_ref()
    }

    /// The body motion dialled in.
    pub fn motion(&self) -> CarMotion {
        self.motion
    }

    /// Moves the car to `motion` (solved on the next frame, or by [`CarView::solve`]).
    pub fn set_motion(&mut self, motion: CarMotion) {
        self.motion = motion;
    }

    /// Solves the dialled-in motion if it changed; a position that assembles becomes the one
    /// drawn.
    pub fn solve(&mut self) {
        let Some(loaded) = &self.loaded else { return };
        if self.solved == Some(self.motion) {
            return;
        }
        let result = loaded.car.position(&self.motion);
        if let Ok(p) = &result {
            self.scene = scene::build(&loaded.car, p);
            self.last_good = Some(p.clone());
        }
        self.current = Some(result);
        self.solved = Some(self.motion);
    }

    /// The dialled-in position as last solved, or why it does not assemble.
    pub fn current(&self) -> Option<&Result<CarPosition, CarError>> {
        self.current.as_ref()
    }

    /// The last position that assembled: the one drawn and tabled.
    pub fn last_good(&self) -> Option<&CarPosition> {
        self.last_good.as_ref()
    }

    /// The 3D scene of the last position that assembled.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The 3D camera.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// The point under the pointer in the 3D view last frame.
    pub fn hovered(&self) -> Option<&Marker> {
        self.hovered.as_ref()
    }

    /// Where the 3D view was drawn last frame (screen points).
    pub fn view_rect(&self) -> Option<egui::Rect> {
        self.view_rect
    }
}
