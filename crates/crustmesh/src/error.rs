//! The error type of every fallible crustmesh function.
//!
//! Errors name the argument and the first offending index (or line, for files), so a user who pasted
//! bad data into the course page, or fed a production file to the CLI, learns what to fix.

use core::fmt;

/// What went wrong, with enough context to find the bad value.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A flat coordinate array whose length is not a multiple of the dimension.
    OddLength {
        /// Name of the argument (`coords`, `points`, ...).
        argument: &'static str,
        /// Its length.
        len: usize,
        /// The dimension it should be a multiple of (2 or 3).
        dim: usize,
    },
    /// A coordinate that is NaN or infinite.
    NonFinite {
        /// Name of the argument.
        argument: &'static str,
        /// Index of the first bad number in the flat array.
        index: usize,
        /// The value found.
        value: f64,
    },
    /// A coordinate whose magnitude is outside the range where the exact predicates are exact
    /// (see [`crate::kernel::predicates::MAX_COORDINATE`] and [`crate::kernel::predicates::MIN_COORDINATE`]).
    OutOfRange {
        /// Name of the argument.
        argument: &'static str,
        /// Index of the first bad number in the flat array.
        index: usize,
        /// The value found.
        value: f64,
    },
    /// More points than the documented limit (see [`crate::delaunay::MAX_POINTS`]).
    TooManyPoints {
        /// Number of points given.
        count: usize,
        /// The limit.
        limit: usize,
    },
    /// A bounding box that is empty, inverted or not finite.
    InvalidBounds {
        /// What is wrong with it.
        reason: &'static str,
    },
    /// A file that could not be read: the line (1-based) and what was expected there.
    Parse {
        /// 1-based line number.
        line: usize,
        /// What was expected and what was found.
        message: String,
    },
    /// A value that is not valid for an option or argument, with the reason.
    InvalidArgument {
        /// Name of the argument or option.
        argument: &'static str,
        /// What is wrong with it.
        message: String,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::OddLength { argument, len, dim } => {
                let each = match (*argument, *dim) {
                    ("segments", _) => "two vertex ids per segment",
                    ("regions", _) => "x, y, attribute, maxArea per region",
                    ("triangles", _) => "three vertex ids per triangle",
                    (_, 3) => "x, y, z per point",
                    _ => "x, y per point",
                };
                write!(f, "{argument}: length {len} is not a multiple of {dim} (expected {each})")
            }
            Error::NonFinite { argument, index, value } => {
                // Spelt as JavaScript does, for the npm package's users.
                let value = if value.is_nan() {
                    "NaN"
                } else if *value > 0.0 {
                    "Infinity"
                } else {
                    "-Infinity"
                };
                write!(f, "{argument}[{index}] is {value}: every coordinate must be a finite number")
            }
            Error::OutOfRange { argument, index, value } => write!(
                f,
                "{argument}[{index}] = {value:e} is outside the range of the exact predicates \
                 (a nonzero magnitude must lie in [{:e}, {:e}])",
                crate::kernel::predicates::MIN_COORDINATE,
                crate::kernel::predicates::MAX_COORDINATE
            ),
            Error::TooManyPoints { count, limit } => {
                write!(f, "{count} points given; the limit is {limit}")
            }
            Error::InvalidBounds { reason } => write!(f, "bounds: {reason}"),
            Error::Parse { line, message } => write!(f, "line {line}: {message}"),
            Error::InvalidArgument { argument, message } => write!(f, "{argument}: {message}"),
        }
    }
}

impl std::error::Error for Error {}

/// Shorthand for results whose error is [`Error`].
pub type Result<T> = core::result::Result<T, Error>;

/// The first panic message not yet taken (a wasm instance is single-threaded).
static PANIC_MESSAGE: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// What the wasm modules' panic hook records, from the hook's payload and location: the first panic's
/// message and place, kept for [`take_panic_message`]. With panic = abort a panic traps the
/// instance, and the trap tells JS nothing; the package's call guard reads the message after it.
pub fn record_panic(payload: &(dyn std::any::Any + Send), location: Option<&std::panic::Location<'_>>) {
    let payload = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".to_string());
    let message = match location {
        Some(l) => format!("{payload} (at {}:{})", l.file(), l.line()),
        None => payload,
    };
    if let Ok(mut slot) = PANIC_MESSAGE.lock() {
        // Keep the first: a later trap while unwinding the JS side would only hide the cause.
        slot.get_or_insert(message);
    }
}

/// The first panic message [`record_panic`] kept since the last call, then forgotten.
pub fn take_panic_message() -> Option<String> {
    PANIC_MESSAGE.lock().ok().and_then(|mut slot| slot.take())
}
