//! Log messages of an instance: FMI statuses, the log categories of the model description, the
//! category switches of fmi2SetDebugLogging, and the message text as the FMI logger expects it.
//!
//! Messages of status Warning go to `logStatusWarning`, Error and Fatal to `logStatusError`;
//! the trim report to `logTrim`, the call trace to `logCalls`. A message is passed on if its
//! category or `logAll` is enabled. At instantiation the two status categories are enabled
//! whatever `loggingOn` says (an error should explain itself), the others only with
//! `loggingOn`; fmi2SetDebugLogging then switches categories as FMI 2.0 specifies (no category
//! named: all of them).

/// fmi2Status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(i32)]
pub enum Status {
    /// All well.
    Ok = 0,
    /// Done, with something to report.
    Warning = 1,
    /// The step was not done (Co-Simulation); the instance may retry.
    Discard = 2,
    /// The call failed; the instance may be reset or freed.
    Error = 3,
    /// The instance cannot be used any more.
    Fatal = 4,
    /// FMI 2.0 asynchronous steps (never returned here).
    Pending = 5,
}

/// A log category of the model description.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Category {
    /// `logStatusWarning`: messages of calls that return Warning.
    StatusWarning,
    /// `logStatusError`: messages of calls that return Discard, Error or Fatal.
    StatusError,
    /// `logAll`: every category.
    All,
    /// `logTrim`: the model's initialization messages (e.g. its trim).
    Trim,
    /// `logCalls`: every function call.
    Calls,
}

impl Category {
    /// Every category.
    pub const ALL: [Category; 5] = [
        Category::StatusWarning,
        Category::StatusError,
        Category::All,
        Category::Trim,
        Category::Calls,
    ];

    /// The name in `<LogCategories>`.
    pub fn name(self) -> &'static str {
        match self {
            Category::StatusWarning => "logStatusWarning",
            Category::StatusError => "logStatusError",
            Category::All => "logAll",
            Category::Trim => "logTrim",
            Category::Calls => "logCalls",
        }
    }

    fn from_name(name: &str) -> Option<Category> {
        Category::ALL.iter().copied().find(|c| c.name() == name)
    }

    /// The category of a status message.
    pub fn of_status(status: Status) -> Category {
        if status >= Status::Error {
            Category::StatusError
        } else {
            Category::StatusWarning
        }
    }
}

/// Where messages go: (status, category name, message). The FFI layer passes them to the
/// importer's logger callback.
pub type Sink = Box<dyn Fn(Status, &str, &str)>;

/// The logger of one instance.
pub struct Logger {
    sink: Option<Sink>,
    enabled: [bool; Category::ALL.len()],
    /// The `<LogCategories>` of the FMU's model description (name, description): the names
    /// fmi2SetDebugLogging accepts.
    known: &'static [(&'static str, &'static str)],
}

/// The categories of a logger not yet given its FMU's (all of [`Category::ALL`]).
const ALL_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", ""),
    ("logStatusError", ""),
    ("logAll", ""),
    ("logTrim", ""),
    ("logCalls", ""),
];

impl std::fmt::Debug for Logger {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Logger")
            .field("enabled", &self.enabled)
            .finish()
    }
}

/// The message text for the FMI logger: '#' starts a variable reference there, so a literal
/// '#' is written "##".
pub fn escape(message: &str) -> String {
    message.replace('#', "##")
}

impl Logger {
    /// A logger writing to `sink` (none: messages are dropped), with debug logging `logging_on`.
    pub fn new(sink: Option<Sink>, logging_on: bool) -> Logger {
        let enabled = Category::ALL
            .map(|c| logging_on || matches!(c, Category::StatusWarning | Category::StatusError));
        Logger {
            sink,
            enabled,
            known: ALL_CATEGORIES,
        }
    }

    /// This logger for an FMU whose model description declares the categories `known`
    /// (name, description).
    pub fn with_categories(mut self, known: &'static [(&'static str, &'static str)]) -> Logger {
        self.known = known;
        self
    }

    /// True if messages of `category` are passed on.
    pub fn enabled(&self, category: Category) -> bool {
        self.enabled[category as usize] || self.enabled[Category::All as usize]
    }

    /// fmi2SetDebugLogging: switch the named categories (all if none is named) to `on`. An
    /// unknown name is an error naming it and the known ones; nothing is switched then.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled = [on; Category::ALL.len()];
            return Ok(());
        }
        let mut chosen = Vec::with_capacity(categories.len());
        for name in categories {
            let declared = self.known.iter().any(|c| c.0 == *name);
            chosen.push(
                Category::from_name(name)
                    .filter(|_| declared)
                    .ok_or_else(|| {
                        let known: Vec<&str> = self.known.iter().map(|c| c.0).collect();
                        format!(
                            "unknown log category \"{name}\" (known: {})",
                            known.join(", ")
                        )
                    })?,
            );
        }
        for c in chosen {
            self.enabled[c as usize] = on;
        }
        Ok(())
    }

    /// Pass `message` on under `category` if that category is enabled.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        if let Some(sink) = &self.sink {
            if self.enabled(category) {
                sink(status, category.name(), &escape(message));
            }
        }
    }

    /// A message of `status` under its status category.
    pub fn status(&self, status: Status, message: &str) {
        self.log(status, Category::of_status(status), message);
    }
}

/// The messages a [`recording`] logger keeps: (status, category, message).
pub type Recorded = std::rc::Rc<std::cell::RefCell<Vec<(Status, String, String)>>>;

/// A logger that records (status, category, message), for tests that drive a model through
/// the core without the C ABI.
pub fn recording(logging_on: bool) -> (Logger, Recorded) {
    let log: Recorded = Default::default();
    let sink_log = log.clone();
    let sink: Sink = Box::new(move |s, c, m| {
        sink_log
            .borrow_mut()
            .push((s, c.to_string(), m.to_string()))
    });
    (Logger::new(Some(sink), logging_on), log)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_pass_without_logging_on_debug_messages_do_not() {
        let (logger, log) = recording(false);
        logger.status(Status::Error, "bad #1");
        logger.log(Status::Ok, Category::Trim, "trim report");
        let log = log.borrow();
        assert_eq!(log.len(), 1);
        assert_eq!(log[0].0, Status::Error);
        assert_eq!(log[0].1, "logStatusError");
        assert_eq!(log[0].2, "bad ##1", "'#' is escaped");
    }

    #[test]
    fn set_debug_logging_switches_categories() {
        let (mut logger, log) = recording(false);
        logger.set_debug_logging(true, &["logTrim"]).unwrap();
        assert!(logger.enabled(Category::Trim) && !logger.enabled(Category::Calls));
        logger.set_debug_logging(false, &[]).unwrap();
        assert!(!logger.enabled(Category::StatusError));
        logger.set_debug_logging(true, &["logAll"]).unwrap();
        assert!(Category::ALL.iter().all(|c| logger.enabled(*c)));
        let err = logger.set_debug_logging(true, &["logNope"]).unwrap_err();
        assert!(err.contains("logNope") && err.contains("logTrim"), "{err}");
        logger.log(Status::Ok, Category::Calls, "x");
        assert_eq!(log.borrow().len(), 1);
    }
}
