//! What a user supplied ([`Param`]) and what would have been valid ([`Range`]).

use super::Short;
use std::fmt;

/// A parameter a user supplies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Param {
    /// The coupling g.
    G,
    /// The half-width N of the mode set.
    N,
    /// The time step.
    Dt,
    /// Steps per run.
    Steps,
    /// Steps discarded before statistics are accumulated.
    BurnIn,
    /// Independent runs.
    Runs,
    /// A relative tolerance.
    Tol,
    /// Order of the (A, B) Taylor series.
    Order,
    /// The cut-off Λ.
    Cutoff,
    /// Smallest q of a grid.
    QMin,
    /// Where the downward shooting stops, as a fraction of Λ.
    QStop,
    /// Number of grid points or samples.
    Points,
    /// Sheet thickness h.
    Thickness,
    /// Young's modulus E.
    Young,
    /// Poisson ratio ν.
    Poisson,
    /// Friction coefficient α.
    Friction,
    /// Density ρ.
    Density,
    /// Damping rate γ.
    DampingRate,
    /// Noise strength D.
    Noise,
    /// First g of a range (`start`).
    From,
    /// Last g of a range (`stop`).
    To,
    /// Step of a range.
    Step,
    /// A checkpoint to continue.
    Resume,
    /// Checkpoints to combine or plot.
    Inputs,
    /// A selection of report scenes.
    Only,
    /// Correlator lags per level.
    CorrLags,
    /// A given SCE Γ_n for the simulator.
    Sce,
    /// Measured time correlations in a checkpoint.
    Correlations,
    /// The 0-D model's quadratic coefficient a.
    A,
    /// The 0-D model's quartic coefficient b.
    B,
    /// A selection of mode sets.
    Modes,
    /// A wall-time budget, seconds.
    Budget,
    /// One task's share of a sweep, `K/M`.
    Shard,
    /// Lags per level of the sampler's autocorrelation record.
    Lags,
    /// Out-of-plane components d_c of the screened closure.
    Components,
    /// The closure of the SCE.
    Closure,
    /// Which continuum solvers to run.
    Method,
    /// Order of the (A, B) series of the continuum's two-point-series column.
    SeriesOrder,
    /// A mode whose C_n(t), R_n(t) the dynamic closure writes.
    Trace,
    /// Index of a job's first run among the seed's streams.
    FirstRun,
    /// An output directory.
    Out,
}

impl Param {
    /// The neutral name, as a Python user would write the keyword argument.
    pub fn name(self) -> &'static str {
        match self {
            Param::G => "g",
            Param::N => "n",
            Param::Dt => "dt",
            Param::Steps => "steps",
            Param::BurnIn => "burn_in",
            Param::Runs => "runs",
            Param::Tol => "tol",
            Param::Order => "order",
            Param::Cutoff => "cutoff",
            Param::QMin => "q_min",
            Param::QStop => "q_stop",
            Param::Points => "points",
            Param::Thickness => "thickness",
            Param::Young => "young",
            Param::Poisson => "poisson",
            Param::Friction => "friction",
            Param::Density => "density",
            Param::DampingRate => "damping_rate",
            Param::Noise => "noise",
            // `from` is a Python keyword; numpy's arange says start/stop/step.
            Param::From => "start",
            Param::To => "stop",
            Param::Step => "step",
            Param::Resume => "resume",
            Param::Inputs => "inputs",
            Param::Only => "only",
            Param::CorrLags => "corr_lags",
            Param::Sce => "sce",
            Param::Correlations => "correlations",
            Param::A => "a",
            Param::B => "b",
            Param::Modes => "modes",
            Param::Budget => "budget",
            Param::Shard => "shard",
            Param::Lags => "lags",
            Param::Components => "components",
            Param::Closure => "closure",
            Param::Method => "method",
            Param::SeriesOrder => "series_order",
            Param::Trace => "trace",
            Param::FirstRun => "first_run",
            Param::Out => "out",
        }
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// What a valid value of a [`Param`] looks like. Numbers only; [`Range::describe`] words it.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Range {
    /// Any finite number.
    Finite,
    /// A finite number ≥ `min`.
    FiniteAtLeast(f64),
    /// A finite number > `min`.
    FiniteAbove(f64),
    /// A finite positive number in `unit`.
    Positive {
        /// The SI unit, for the reader.
        unit: &'static str,
    },
    /// A number > `min` (a range step).
    Above(f64),
    /// A whole number ≥ `min`.
    AtLeast(u64),
    /// `lo < x < hi`.
    Open {
        /// Exclusive lower end.
        lo: f64,
        /// Exclusive upper end.
        hi: f64,
    },
    /// `lo <= x < hi`.
    RightOpen {
        /// Inclusive lower end.
        lo: f64,
        /// Exclusive upper end.
        hi: f64,
    },
    /// `lo < x <= hi`.
    LeftOpen {
        /// Exclusive lower end.
        lo: f64,
        /// Inclusive upper end.
        hi: f64,
    },
    /// `lo <= x <= hi` for a whole number.
    Between {
        /// Inclusive lower end.
        lo: u64,
        /// Inclusive upper end.
        hi: u64,
    },
    /// `0 < x < other = bound` (a grid's q_min below the cut-off).
    OpenBelow {
        /// The other parameter.
        other: Param,
        /// Its value.
        bound: f64,
    },
    /// `x < other = bound` for a whole number (burn-in below the steps).
    Below {
        /// The other parameter.
        other: Param,
        /// Its value.
        bound: u64,
    },
    /// `x >= other = bound`, else a range would be empty.
    NotBelow {
        /// The other parameter.
        other: Param,
        /// Its value.
        bound: f64,
    },
    /// A finite number on the physical (A, B) branch, `lo <= g <= hi`.
    OnBranch {
        /// The lower fold.
        lo: f64,
        /// The upper fold.
        hi: f64,
    },
    /// > 0 for the linear model, which has no stationary state at g = 0.
    PositiveForLinear,
    /// At most `max` points in a range (it would give `points`).
    MaxPoints {
        /// Points the range would give.
        points: f64,
        /// The cap.
        max: usize,
    },
    /// A size whose memory fits the machine.
    Memory {
        /// GiB the size needs.
        need_gib: f64,
        /// GiB of this machine.
        have_gib: f64,
        /// The largest size that fits in 80 % of it.
        max: usize,
    },
    /// At least `min` points on a ray, so that a fit is possible.
    Fit {
        /// Points a fit needs.
        min: usize,
    },
    /// A finite g whose lattice solution Γ ∝ √g·n_max⁴ stays representable: `0 <= g <= max`.
    Representable {
        /// The largest g.
        max: f64,
    },
    /// One of these names.
    OneOf(&'static [&'static str]),
    /// At least one value.
    NonEmpty,
    /// Friction given directly, or as density and damping rate.
    FrictionForm,
    /// x ≥ 0 and other ≥ 0, not both 0.
    NotBothZero {
        /// The other parameter.
        other: Param,
    },
    /// An even whole number `lo <= p <= hi` (p: lags per level of a correlator).
    EvenBetween {
        /// Inclusive lower end.
        lo: usize,
        /// Inclusive upper end.
        hi: usize,
    },
    /// One value per mode of the (2N+1)² box.
    PerMode {
        /// (2N+1)².
        len: usize,
    },
    /// A checkpoint of this very configuration.
    SameConfig,
    /// A checkpoint with the same correlator setting (`file`: its lags per level, `asked`:
    /// the configuration's; `None` for none).
    SameCorrelations {
        /// The checkpoint's.
        file: Option<usize>,
        /// The configuration's.
        asked: Option<usize>,
    },
    /// A checkpoint whose runs and modes match its configuration.
    Consistent,
    /// White noise: the Metropolis–Hastings sampler draws from exp(−2E), the stationary law of
    /// the white-noise equation only.
    WhiteNoiseOnly,
    /// Not measured by the sampler (its chain is not the physical dynamics).
    NotForSampler,
    /// A checkpoint with the autocorrelation record the run asks for (or without one).
    SameAutocorr,
    /// A checkpoint of the current format (`file`: its version).
    FormatVersion {
        /// The file's format version.
        file: u32,
        /// The version this build writes.
        current: u32,
    },
    /// Checkpoints of one configuration (runs and first run aside).
    Mergeable,
    /// Checkpoints with disjoint run ranges (they overlap at `run`).
    Disjoint {
        /// The first run in two of them.
        run: usize,
    },
    /// Checkpoints whose runs are all finished.
    AllFinished,
    /// A checkpoint with time correlations measured.
    Measured,
    /// Runs whose correlators share one lag grid.
    SameLags,
    /// A readable checkpoint file (`reason` is what reading or parsing said).
    Readable {
        /// The I/O or parse error.
        reason: String,
    },
    /// A file that parses as a checkpoint (`reason` is what the parser said).
    Checkpoint {
        /// The parse error.
        reason: String,
    },
    /// A checkpoint whose runs have all reached their last step.
    Finished,
    /// `K/M`: two whole numbers with `0 <= K < M` (a task's index and the number of tasks).
    ShardForm,
    /// A list without repeated values.
    Distinct,
    /// Defined only for the screened closure (`--closure screened`).
    ScreenedOnly,
    /// Defined only for the first order (`--closure first`).
    FirstOnly,
    /// A number > 0, or `auto` with exp-lm on the cubic model (the advised step is exp-lm's).
    PositiveOrAuto,
    /// A mode of the mode set, written `nx,ny`.
    InModeSet,
    /// Defined only for the dynamic closure (`--closure dynamic`).
    DynamicOnly,
    /// A directory, or a path where one can be made (not an existing file).
    Directory,
    /// A value that, with the other inputs `with`, makes `quantity` = 10^`log10`, beyond the
    /// normal range of a double (2.2e-308 … 1.8e308).
    Unrepresentable {
        /// What overflows or underflows.
        quantity: &'static str,
        /// Its decimal logarithm.
        log10: f64,
        /// The other inputs, as given.
        with: Vec<(Param, String)>,
    },
    /// A partial report that would leave out `scenes` of the report already in its directory,
    /// which it cannot keep (`why`).
    KeepsReport {
        /// The scenes it would leave out.
        scenes: String,
        /// Why they cannot be kept.
        why: &'static str,
    },
}

impl Range {
    /// Word the range for a parameter spelled `name` (the library passes [`Param::name`], the
    /// binary its flag). `flag` turns another parameter into the same spelling.
    pub fn describe(&self, name: &str, flag: &dyn Fn(Param) -> String) -> String {
        match self {
            Range::Finite => "must be a finite number".into(),
            Range::FiniteAtLeast(m) => format!("must be a finite number >= {}", Short(*m)),
            Range::FiniteAbove(m) => format!("must be a finite number > {}", Short(*m)),
            Range::Positive { unit } => format!("must be a finite positive number ({unit})"),
            Range::Above(m) => format!("must be > {}", Short(*m)),
            Range::AtLeast(m) => format!("must be at least {m}"),
            Range::Open { lo, hi } => {
                format!("must satisfy {} < {name} < {}", Short(*lo), Short(*hi))
            }
            Range::RightOpen { lo, hi } => {
                format!("must satisfy {} <= {name} < {}", Short(*lo), Short(*hi))
            }
            Range::LeftOpen { lo, hi } => {
                format!("must satisfy {} < {name} <= {}", Short(*lo), Short(*hi))
            }
            Range::Between { lo, hi } => format!("must satisfy {lo} <= {name} <= {hi}"),
            Range::OpenBelow { other, bound } => {
                format!(
                    "must satisfy 0 < {name} < {} = {}",
                    other.name(),
                    Short(*bound)
                )
            }
            Range::Below { other, bound } => format!("must be < {} = {bound}", flag(*other)),
            Range::NotBelow { other, bound } => format!(
                "must be >= {} = {} (the range would be empty)",
                flag(*other),
                Short(*bound)
            ),
            Range::OnBranch { lo, hi } => {
                format!("must be a finite number in [{}, {}]", Short(*lo), Short(*hi))
            }
            Range::PositiveForLinear => {
                "must be > 0 for the linear model (it has no stationary state at g = 0)".into()
            }
            Range::MaxPoints { points, max } => {
                format!("gives {points:.0} points; at most {max} allowed")
            }
            Range::Memory {
                need_gib,
                have_gib,
                max,
            } => format!(
                "needs {need_gib:.1} GiB, more than 80% of this machine's {have_gib:.1} GiB; \
                 {name} <= {max} fits"
            ),
            Range::Fit { min } => format!("must be >= {min} (a ray needs {min} points to fit)"),
            Range::Representable { max } => format!(
                "must satisfy 0 <= {name} <= {max:e} (beyond, the iteration leaves the range of a double)"
            ),
            Range::OneOf(names) => {
                format!("must be a comma-separated list of: {}", names.join(", "))
            }
            Range::NonEmpty => "give at least one value".into(),
            Range::FrictionForm => format!(
                "give {}, or {} with {}",
                flag(Param::Friction),
                flag(Param::Density),
                flag(Param::DampingRate)
            ),
            // p: the correlator's lags per level, as the literature (Ramírez et al.) names it.
            Range::EvenBetween { lo, hi } => {
                format!("must be an even number with {lo} <= p <= {hi}")
            }
            Range::PerMode { len } => format!("must hold one Gamma per mode of the box, {len}"),
            Range::SameConfig => "was written by a different configuration (g, n, modes, noise, \
                 dt, steps, burn-in, runs, seed, integrator, linear must all match)"
                .into(),
            Range::SameCorrelations { file, asked } => match (file, asked) {
                (None, _) => "was made without correlations: resume it without them, or start \
                     a new run with them"
                    .into(),
                (Some(p), None) => {
                    format!("was made with correlations (p = {p}): resume it with them")
                }
                (Some(p), Some(q)) => {
                    format!("was made with {p} correlator lags per level, not {q}")
                }
            },
            Range::Consistent => "is corrupt: wrong number of runs or modes".into(),
            Range::WhiteNoiseOnly => "must be white: the sampler draws from exp(-2E), the \
                 stationary law of white noise only"
                .into(),
            Range::NotForSampler => "is not available with the sampler (its chain is not the \
                 physical dynamics)"
                .into(),
            Range::SameAutocorr => "has a different autocorrelation record (its lags per level or orbits) than \
                 this run asks for"
                .into(),
            Range::FormatVersion { file, current } => format!(
                "is checkpoint format {file}, this build continues only format {current} \
                 (format 1 used Box-Muller normals): rerun it from the start"
            ),
            Range::Mergeable => "must share g, n, modes, noise, dt, steps, burn-in, seed, \
                 integrator, linear and correlations"
                .into(),
            Range::Disjoint { run } => format!("have overlapping run ranges at run {run}"),
            Range::AllFinished => "contain unfinished runs: resume them first".into(),
            Range::Measured => "were not measured in this run".into(),
            Range::NotBothZero { other } => {
                format!("{name}, {} >= 0, not both 0", other.name())
            }
            Range::SameLags => "differ in their lags between runs: finish every run first".into(),
            Range::Readable { reason } => format!("cannot be read: {reason}"),
            Range::Checkpoint { reason } => format!("is not a valid checkpoint: {reason}"),
            Range::Finished => "must hold finished runs only".into(),
            Range::ShardForm => "must be K/M with whole numbers 0 <= K < M (this task's index \
                 and the number of tasks, e.g. 0/4 for the first of four)"
                .into(),
            Range::Distinct => "must not repeat a value".into(),
            Range::ScreenedOnly => {
                "is defined only for the screened closure (closure = screened)".into()
            }
            Range::FirstOnly => "is defined only for the first order (closure = first)".into(),
            Range::PositiveOrAuto => "must be a number > 0, or auto with integrator exp-lm and \
                 the cubic model (the advised step is exp-lm's)"
                .into(),
            Range::InModeSet => {
                "must be a mode nx,ny of the mode set (0 < nx² + ny², inside the box or disk)".into()
            }
            Range::DynamicOnly => {
                "is defined only for the dynamic closure (closure = dynamic)".into()
            }
            Range::Directory => "is a file: give a directory (it is made if it does not exist)"
                .into(),
            Range::Unrepresentable {
                quantity,
                log10,
                with,
            } => {
                let others: Vec<String> = with
                    .iter()
                    .map(|(p, v)| format!("{} = {v}", flag(*p)))
                    .collect();
                format!(
                    "with {} makes {quantity} = 10^{log10:.1}, beyond the range of a double \
                     (2.2e-308 to 1.8e308)",
                    others.join(", ")
                )
            }
            Range::KeepsReport { scenes, why } => format!(
                "would leave out {scenes}, the other scenes of the report already in the output \
                 directory, and {why}: run every scene (cached simulations are reused) or write \
                 to another directory"
            ),
        }
    }
}
