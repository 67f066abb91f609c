//! # ftarm — kinematic fault tolerance of redundant robot arms
//!
//! The headless core of ftarm: the measures of Ben-Gharbia, Maciejewski and Roberts,
//! "Modifying the Kinematic Structure of an Anthropomorphic Arm to Improve Fault Tolerance",
//! ICRA 2015. For the 6×n Jacobian J of a serial arm, drop column f to get ᶠJ (eq. 2), take its
//! smallest singular value ᶠσm, and call **K = min_f ᶠσm** (eq. 3) the arm's tolerance to one
//! locked joint; I = σ₆/σ₁ (eq. 7) is its isotropy. This crate computes them, their analytic
//! gradients (eqs. 11–17), the self-motion stepper of eq. 8 and the paper's studies (§III–IV).
//! It depends on nalgebra, serde, serde_json, rand and (natively) rayon, never on a UI.
//!
//! ```
//! use ftarm::{Kinematics, Stepper, StepperConfig, analyze, preset};
//!
//! // The Table III arm at its design configuration, eq. 18 (its home pose).
//! let robot = preset("optimized").expect("a shipped preset");
//! let theta = robot.home().to_vec();
//! let j = Kinematics::new(&robot, &theta).jacobian();
//! let m = analyze(&j).measures;
//! assert!((m.k - 0.366752).abs() < 1e-6); // K (eq. 3), as printed in the paper: 0.3672
//! assert_eq!(m.worst + 1, 2); // the worst failure is joint 2
//!
//! // The fast kernel gives the same K without n + 1 SVDs.
//! let kernel = ftarm::FaultKernel::new(&robot);
//! assert!((kernel.k(&theta) - m.k).abs() < 1e-12);
//!
//! // Self-motion (eq. 8) from another start: K rises while the end effector holds still.
//! let start: Vec<f64> = [0.0_f64, -140.0, 150.0, -60.0, -170.0, 40.0, -100.0]
//!     .iter()
//!     .map(|d| d.to_radians())
//!     .collect();
//! let k0 = kernel.k(&start);
//! let mut stepper = Stepper::new(robot, start, &[], StepperConfig::default())?;
//! let summary = stepper.run(10_000, |_| false);
//! assert!(stepper.measures().k > k0 + 0.2);
//! assert!(stepper.max_pose_error().0 < 1e-9);
//! # let _ = summary;
//! # Ok::<(), ftarm::Error>(())
//! ```
//!
//! One configuration's report, and an error that names the caller's field apart from its
//! words, so that each front end writes it its own way (the CLI as `--theta-deg`, Python as the
//! keyword):
//!
//! ```
//! use ftarm::model::joint_angles::OutsideLimits;
//! use ftarm::{ConfigReport, preset};
//!
//! let robot = preset("optimized").expect("a shipped preset");
//! let report = ConfigReport::of_robot(&robot, robot.home());
//! assert!((report.k - 0.366752).abs() < 1e-6 && report.worst_joint == 2); // eq. 18
//! assert_eq!(report.grad_k.as_ref().map(Vec::len), Some(7)); // ∇K (eq. 11)
//!
//! let e = robot
//!     .admit_theta_deg(&[0.0; 3], "theta_deg", OutsideLimits::Refuse)
//!     .expect_err("three angles for seven joints");
//! assert_eq!(e.field_name(), Some("theta_deg"));
//! let shouted = e.spelled(&|field| field.to_uppercase()); // a front end's own spelling
//! assert!(shouted.to_string().starts_with("THETA_DEG: expected 7 joint angles"));
//! ```
//!
//! # Layout
//!
//! By layer, as Pinocchio separates its model, spatial algebra, algorithms and parsers
//! (ARCHITECTURE.md has the data path and a "where is X" table):
//!
//! - [`model`]: the robot — DH rows, the validated [`Robot`], its JSON form and the presets;
//! - [`spatial`]: frames and the pose error;
//! - [`mod@reference`]: FK and J (eq. 1), ∂J/∂θ (eq. 13), every measure by full SVDs (eqs. 2–7)
//!   and the analytic gradients (eqs. 11–17) — the slow, obviously-right path;
//! - [`kernel`]: the fast path for K, K > γ, ∇K, ∇I and one stepper step's analysis;
//! - [`linalg`]: the dense linear algebra both paths use (depends on nothing else here);
//! - [`solvers`]: one Newton pose corrector, one nullspace projector and one min-norm-hull
//!   ascent direction, shared by the stepper, the IK and the manifold ascent; and the blocks
//!   of the studies: sampling, IK, the ascent of K and self-motion loop tracing;
//! - [`report`]: the report of one configuration (K, F, I, σ, every ᶠσm, J, ∇K, ∇I, pose);
//! - [`stepper`]: the self-motion stepper of eq. 8;
//! - [`job`]: the job machinery — progress and cancellation ([`Control`]), resumable jobs,
//!   coarse-to-fine unit orders, the parallel map and per-unit seeds;
//! - [`analysis`]: the paper's studies (§III–IV), each seeded, cancellable and resumable;
//! - [`study`]: the studies behind one trait — shards, partial files, merging, result files;
//! - [`mod@file`]: bounded reads and atomic writes of the files a user names (on wasm32 every
//!   file operation is an error);
//! - [`io`]: robot files and raw matrices; [`workload`]: the shared benchmark workloads.

pub mod analysis;
pub mod cpu;
pub mod error;
pub mod file;
pub mod io;
pub mod job;
pub mod kernel;
pub mod linalg;
pub mod model;
pub mod reference;
pub mod report;
pub mod solvers;
pub mod spatial;
pub mod stepper;
pub mod study;
pub mod task_space;
pub mod workload;

pub use error::{Error, Result};
#[cfg(not(target_arch = "wasm32"))]
pub use io::robot_file::{load_robot, load_robot_with};
pub use job::{AnalysisError, Control};
pub use kernel::{FailureValues, FastAnalysis, FaultKernel};
pub use model::dh::Convention;
pub use model::presets::{PRESETS, preset};
pub use model::robot::Robot;
pub use model::spec::{JointSpec, RobotSpec, ToolSpec};
pub use reference::gradients::{Gradients, gradients};
pub use reference::kinematics::{Jacobian, Kinematics};
pub use reference::measures::{FaultAnalysis, FaultMeasures, analyze};
pub use report::ConfigReport;
pub use solvers::Arm;
pub use spatial::frame::Frame;
pub use stepper::{Finish, StepOutcome, Stepper, StepperConfig};
