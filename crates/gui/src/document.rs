//! The suspension being edited: the draft the editor shows, the last valid version the views
//! draw, where it lives on disk and whether it has unsaved changes.
//!
//! Every check is the library's: a draft is valid exactly when
//! [`Suspension::from_toml_str`] accepts its [`Suspension::to_toml_string`], so the editor
//! shows the same error, naming the same key, that the CLI prints for the file.

use hardpoint_characteristics::Analyser;
use hardpoint_kinematics::{AxisSigns, FileError, Side, Suspension};
use std::path::{Path, PathBuf};

/// The bundled example: the VulpesR rear corner of the FS-BMK thesis.
pub const EXAMPLE_TOML: &str = include_str!("../../../examples/vulpes-r/suspension.toml");

/// The name the example is shown with until it is saved somewhere.
pub const EXAMPLE_NAME: &str = "VulpesR example";

/// The bundled example, parsed.
///
/// # Panics
/// Never: the file is checked by this crate's tests and by the library's.
pub fn example() -> Suspension {
    Suspension::from_toml_str(EXAMPLE_TOML, "examples/vulpes-r/suspension.toml")
        .expect("the bundled example is valid")
}

/// A valid suspension ready for the views: the analyser and the frame maps.
#[derive(Clone, Debug)]
pub struct Model {
    /// The suspension (valid).
    pub susp: Suspension,
    /// Its analyser.
    pub analyser: Analyser,
    /// The side of the vehicle the corner is on.
    pub side: Side,
    /// File frame ↔ corner frame.
    pub signs: AxisSigns,
}

impl Model {
    /// Prepares a suspension that [`Suspension::from_toml_str`] accepted.
    pub fn new(susp: Suspension) -> Result<Model, String> {
        let analyser = Analyser::new(&susp).map_err(|e| e.to_string())?;
        let side = susp.side().map_err(|e| e.to_string())?;
        let signs = susp.signs().map_err(|e| e.to_string())?;
        Ok(Model {
            susp,
            analyser,
            side,
            signs,
        })
    }
}

/// Checks a draft with the library, exactly as if it had been saved and loaded again.
pub fn validate(draft: &Suspension) -> Result<Suspension, FileError> {
    Suspension::from_toml_str(&draft.to_toml_string(), "edit")
}

/// The open suspension.
#[derive(Clone, Debug)]
pub struct Document {
    /// What the editor shows (may be invalid).
    pub draft: Suspension,
    /// The content of the file on disk (or of the example): unsaved changes are
    /// `draft != saved`.
    pub saved: Suspension,
    /// The file, if the document has one.
    pub path: Option<PathBuf>,
    /// The library's verdict on the draft.
    pub error: Option<FileError>,
    /// The last valid draft, drawn and analysed.
    pub model: Model,
    /// Increases every time `model` changes (cache key of the derived views).
    pub revision: u64,
}

impl Document {
    /// A document for a valid suspension loaded from `path` (or the example when `None`).
    pub fn new(susp: Suspension, path: Option<PathBuf>) -> Result<Document, String> {
        let model = Model::new(susp.clone())?;
        Ok(Document {
            draft: susp.clone(),
            saved: susp,
            path,
            error: None,
            model,
            revision: 0,
        })
    }

    /// The bundled example, unsaved.
    pub fn example() -> Document {
        Document::new(example(), None).expect("the bundled example is valid")
    }

    /// Reads a suspension file.
    pub fn open(path: &Path) -> Result<Document, FileError> {
        let susp = Suspension::load(path)?;
        Document::new(susp, Some(path.to_path_buf())).map_err(|message| FileError {
            file: path.display().to_string(),
            location: None,
            key: None,
            message,
        })
    }

    /// Whether the draft differs from the file.
    pub fn is_dirty(&self) -> bool {
        self.draft != self.saved
    }

    /// The title: the suspension's name, else the file name, else the example's.
    pub fn title(&self) -> String {
        let file = self
            .path
            .as_ref()
            .and_then(|p| p.file_name())
            .map(|f| f.to_string_lossy().into_owned());
        match (&self.draft.name, file) {
            (Some(n), Some(f)) => format!("{n} ({f})"),
            (Some(n), None) => n.clone(),
            (None, Some(f)) => f,
            (None, None) => EXAMPLE_NAME.to_string(),
        }
    }

    /// Re-checks the draft after an edit; a valid draft becomes the model.
    ///
    /// Returns whether the model changed.
    pub fn draft_changed(&mut self) -> bool {
        match validate(&self.draft) {
            Ok(valid) => {
                self.error = None;
                if valid == self.model.susp {
                    return false;
                }
                match Model::new(valid) {
                    Ok(m) => {
                        self.model = m;
                        self.revision += 1;
                        true
                    }
                    Err(message) => {
                        self.error = Some(FileError {
                            file: "edit".into(),
                            location: None,
                            key: None,
                            message,
                        });
                        false
                    }
                }
            }
            Err(e) => {
                self.error = Some(e);
                false
            }
        }
    }

    /// The error for `key` (e.g. `"hardpoints.LCA3"`, `"wheel.radius"`), if the draft's error
    /// names it.
    pub fn error_for(&self, key: &str) -> Option<&str> {
        self.error
            .as_ref()
            .filter(|e| e.key.as_deref() == Some(key))
            .map(|e| e.message.as_str())
    }

    /// Writes the draft to `path` atomically, refusing an invalid draft (the CLI could not
    /// read it back).
    pub fn save_as(&mut self, path: &Path) -> Result<(), String> {
        if let Some(e) = &self.error {
            return Err(format!(
                "not saved: the suspension is invalid ({}{})",
                e.key
                    .as_deref()
                    .map(|k| format!("{k}: "))
                    .unwrap_or_default(),
                e.message
            ));
        }
        hardpoint_kinematics::write_atomic(path, self.draft.to_toml_string().as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        self.saved = self.draft.clone();
        self.path = Some(path.to_path_buf());
        Ok(())
    }
}

/// The most recently used files, newest first, kept in a small text file (one path a line).
#[derive(Clone, Debug, Default)]
pub struct RecentFiles {
    /// Where the list is stored; `None` keeps it in memory only (tests, screenshots).
    pub store: Option<PathBuf>,
    /// The files.
    pub files: Vec<PathBuf>,
}

/// How many recent files are kept.
pub const MAX_RECENT: usize = 10;

impl RecentFiles {
    /// The list stored in the user's configuration folder (`$HARDPOINT_GUI_CONFIG`, else
    /// `$XDG_CONFIG_HOME/hardpoint`, `~/.config/hardpoint` or `%APPDATA%\hardpoint`).
    pub fn load_default() -> RecentFiles {
        let store = config_dir().map(|d| d.join("recent-files.txt"));
        let files = store
            .as_ref()
            .and_then(|s| std::fs::read_to_string(s).ok())
            .map(|text| {
                text.lines()
                    .filter(|l| !l.trim().is_empty())
                    .map(PathBuf::from)
                    .take(MAX_RECENT)
                    .collect()
            })
            .unwrap_or_default();
        RecentFiles { store, files }
    }

    /// Moves `path` to the top of the list and stores it. A failure to store is returned as a
    /// message (the list still changes in memory).
    pub fn add(&mut self, path: &Path) -> Result<(), String> {
        let path = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        self.files.retain(|p| p != &path);
        self.files.insert(0, path);
        self.files.truncate(MAX_RECENT);
        self.store()
    }

    /// Removes a file (e.g. one that no longer opens) and stores the list.
    pub fn remove(&mut self, path: &Path) -> Result<(), String> {
        self.files.retain(|p| p != path);
        self.store()
    }

    fn store(&self) -> Result<(), String> {
        let Some(store) = &self.store else {
            return Ok(());
        };
        if let Some(dir) = store.parent() {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
        let text: String = self
            .files
            .iter()
            .map(|p| format!("{}\n", p.display()))
            .collect();
        hardpoint_kinematics::write_atomic(store, text.as_bytes())
            .map_err(|e| format!("cannot store the recent files in {}: {e}", store.display()))
    }
}

fn config_dir() -> Option<PathBuf> {
    let env = |k: &str| {
        std::env::var_os(k)
            .filter(|v| !v.is_empty())
            .map(PathBuf::from)
    };
    if let Some(d) = env("HARDPOINT_GUI_CONFIG") {
        return Some(d);
    }
    if let Some(d) = env("XDG_CONFIG_HOME") {
        return Some(d.join("hardpoint"));
    }
    if cfg!(windows) {
        return env("APPDATA").map(|d| d.join("hardpoint"));
    }
    env("HOME").map(|h| {
        if cfg!(target_os = "macos") {
            h.join("Library/Application Support/hardpoint")
        } else {
            h.join(".config/hardpoint")
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use hardpoint_kinematics::Hardpoint;

    #[test]
    fn example_is_valid_and_clean() {
        let d = Document::example();
        assert!(!d.is_dirty());
        assert!(d.error.is_none());
        assert_eq!(d.title(), "VulpesR rear");
    }

    #[test]
    fn invalid_edit_keeps_last_model_and_names_the_key() {
        let mut d = Document::example();
        d.draft.hardpoints[Hardpoint::Uca3] = d.draft.hardpoints[Hardpoint::Lca3];
        assert!(!d.draft_changed());
        let e = d.error.as_ref().expect("coincident kingpin is an error");
        assert_eq!(e.key.as_deref(), Some("hardpoints.LCA3"));
        assert!(d.error_for("hardpoints.LCA3").is_some());
        assert_eq!(d.model.susp, d.saved);
        assert!(d.is_dirty());
        assert!(d.save_as(Path::new("/nonexistent/x.toml")).is_err());
    }

    #[test]
    fn valid_edit_changes_model_and_revision() {
        let mut d = Document::example();
        d.draft.hardpoints[Hardpoint::Lca3].x += 1.0;
        assert!(d.draft_changed());
        assert_eq!(d.revision, 1);
        assert_eq!(d.model.susp, d.draft);
    }

    #[test]
    fn save_writes_what_load_reads() {
        let dir = std::env::temp_dir().join(format!("hardpoint-gui-doc-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("s.toml");
        let mut d = Document::example();
        d.draft.wheel.radius = 220.0;
        d.draft_changed();
        d.save_as(&f).unwrap();
        assert!(!d.is_dirty());
        let back = Document::open(&f).unwrap();
        assert_eq!(back.draft, d.draft);
        let mut r = RecentFiles {
            store: Some(dir.join("recent.txt")),
            files: vec![],
        };
        r.add(&f).unwrap();
        r.add(&f).unwrap();
        assert_eq!(r.files.len(), 1);
        std::fs::remove_dir_all(&dir).ok();
    }
}
