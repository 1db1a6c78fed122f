//! The figures babble reproduces: what each runs, and what the paper says about it. Kept with
//! the experiments, below the figures that draw them, because an output directory's rule must
//! know a figure's files by its ID.

/// A figure whose data is a parameter sweep: error over epochs per value, final error per value.
#[derive(Clone, Copy, Debug)]
pub struct SweepPlan {
    pub preset: &'static str,
    /// Keys set for every value (as for `--set`).
    pub fixed: &'static [&'static str],
    pub key: &'static str,
    pub values: &'static [&'static str],
    /// The swept quantity's symbol and its unit as shown (empty for none).
    pub symbol: &'static str,
    pub unit: &'static str,
    /// Multiplies a value for display (1 m → 100 cm).
    pub display_scale: f64,
}

/// A figure of a few learner states drawn in joint space or the workspace.
impl SweepPlan {
    /// `R (rad)`, `P`.
    pub fn axis_label(&self) -> String {
        if self.unit.is_empty() {
            self.symbol.to_string()
        } else {
            format!("{} ({})", self.symbol, self.unit)
        }
    }

    /// A value as shown: scaled to the display unit (`0.02` m → `2` cm).
    pub fn display_value(&self, label: &str) -> String {
        match label.parse::<f64>() {
            Ok(v) if self.display_scale != 1.0 => {
                format!("{}", (v * self.display_scale * 1e6).round() / 1e6)
            }
            _ => label.to_string(),
        }
    }

    /// `R = 0.2 rad`, `P = 3`, `least-squares`.
    pub fn legend(&self, label: &str) -> String {
        let v = self.display_value(label);
        match (self.symbol, self.unit) {
            ("solver", _) => v,
            (s, "") => format!("{s} = {v}"),
            (s, u) => format!("{s} = {v} {u}"),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SnapshotPlan {
    /// Fig. 2: motor babbling (a) against goal babbling (b).
    MotorVsGoal,
    /// Fig. 3: plain goal-directed exploration drifting, four moments.
    DirectDrift,
    /// Fig. 5: initial, orientation, expansion, tuning.
    Stages,
    /// Fig. 6: home postures (0, π/2) and (π/2, 0).
    HomePostures,
    /// Fig. 9: 10-DOF position control, target grid, reached grid, postures.
    Redundant,
}

/// One learner of a figure drawn against samples: its name in the legend and its keys.
#[derive(Clone, Copy, Debug)]
pub struct Series {
    pub label: &'static str,
    /// Keys set for this learner after the panel's (as for `--set`), in groups.
    pub sets: &'static [&'static [&'static str]],
}

/// One panel of a figure drawn against samples: a task and the learners compared on it.
#[derive(Clone, Copy, Debug)]
pub struct SamplesPanel {
    /// The panel's short name, which also prefixes its runs' labels in `ID.csv`.
    pub name: &'static str,
    pub preset: &'static str,
    /// Keys set for every learner of the panel, in groups.
    pub fixed: &'static [&'static [&'static str]],
    pub series: &'static [Series],
}

impl SamplesPanel {
    /// The label of `series`'s runs in the figure's data: `m = 5: batch`.
    pub fn run_label(&self, series: &Series) -> String {
        format!("{}: {}", self.name, series.label)
    }
}

#[derive(Clone, Copy, Debug)]
pub enum Plan {
    Sweep(SweepPlan),
    /// The gradient solver against the least-squares solver, over epochs and over time.
    Solvers(SweepPlan),
    Snapshots(SnapshotPlan),
    /// The paper's open conventions (eqs. 14, 16) under each combination, side by side.
    Conventions,
    /// One 3-D estimate reaching the corners of its target cube, and each joint's use.
    Reach,
    /// Learners compared on one axis of samples, panel by panel (online goal babbling's
    /// figures).
    Samples(&'static [SamplesPanel]),
}

#[derive(Clone, Copy, Debug)]
pub struct Figure {
    pub id: &'static str,
    pub title: &'static str,
    /// The paper's stated result, quoted or closely paraphrased, for the report.
    pub paper: &'static str,
    pub plan: Plan,
}

/// Evaluations every 10 (height) or 100 (position) epochs, so the log-epoch curves show the
/// early stages; evaluating draws no random numbers, so it does not change the learning.
const HEIGHT_EVAL: &[&str] = &["eval_every=10"];
const POSITION_EVAL: &[&str] = &["eval_every=100"];
const HUMANOID_EVAL: &[&str] = &["eval_every=500"];

const R_VALUES: &[&str] = &["0.05", "0.1", "0.15", "0.2", "0.5", "1.0"];
const P_VALUES: &[&str] = &["1", "2", "3", "5", "10"];

pub const FIGURES: &[Figure] = &[
    Figure {
        id: "fig2",
        title: "Motor babbling (a) against goal babbling (b), 2-DOF height task",
        paper: "Direct inverse learning from random motor babbling does not yield a correct \
                inverse estimate because of the nonconvex redundancy manifolds; goal babbling \
                finds an accurate solution (Fig. 2).",
        plan: Plan::Snapshots(SnapshotPlan::MotorVsGoal),
    },
    Figure {
        id: "fig3",
        title: "Plain goal-directed exploration, four moments",
        paper: "Plain goal-directed exploration does not reliably invert causality: the \
                estimate drifts in its orthogonal direction, where no training data is \
                available (Fig. 3).",
        plan: Plan::Snapshots(SnapshotPlan::DirectDrift),
    },
    Figure {
        id: "fig5",
        title: "Goal babbling's stages on the 2-DOF height task",
        paper: "The estimate is initialised around the home posture (a), aligns with the \
                steepest direction (b, orientation), unfolds while the error falls rapidly \
                (c, expansion) and finds the nonlinearities needed for the extreme heights \
                (d, tuning) (Fig. 5).",
        plan: Plan::Snapshots(SnapshotPlan::Stages),
    },
    Figure {
        id: "fig6",
        title: "The outcome for two home postures",
        paper: "The estimate aligns with the most efficient direction from the home posture; \
                learning also succeeds from the singular posture (π/2, 0), where symmetry is \
                broken by the random variations, with two possible outcomes (Fig. 6).",
        plan: Plan::Snapshots(SnapshotPlan::HomePostures),
    },
    Figure {
        id: "fig7a",
        title: "Height task: exploration range R",
        paper: "Higher R converges faster but to a higher error; for R = 0.05 not all trials \
                have converged after 10 000 epochs; for R ≥ 0.15 all trials converge to 1–2 cm.",
        plan: Plan::Sweep(SweepPlan {
            preset: "fig7-height",
            fixed: HEIGHT_EVAL,
            key: "range_rad",
            values: R_VALUES,
            symbol: "R",
            unit: "rad",
            display_scale: 1.0,
        }),
    },
    Figure {
        id: "fig7b",
        title: "Height task: polynomial degree P",
        paper: "The speed of convergence does not differ much between degrees; higher degrees \
                approximate more accurately: first and second order polynomials do not reach \
                the accuracy of P ≥ 3.",
        plan: Plan::Sweep(SweepPlan {
            preset: "fig7-height",
            fixed: HEIGHT_EVAL,
            key: "degree",
            values: P_VALUES,
            symbol: "P",
            unit: "",
            display_scale: 1.0,
        }),
    },
    Figure {
        id: "fig7c",
        title: "Height task: number of joints m",
        paper: "Rapid, reliable decrease of the error for every m in every trial; the 50-DOF \
                arm is controlled to about 2 cm after 10 000 epochs.",
        plan: Plan::Sweep(SweepPlan {
            preset: "fig7-height",
            fixed: HEIGHT_EVAL,
            key: "joints",
            values: &["2", "5", "10", "20", "50"],
            symbol: "m",
            unit: "",
            display_scale: 1.0,
        }),
    },
    Figure {
        id: "fig8a",
        title: "Position task: exploration range R",
        paper: "Higher R converges faster; the converged error differs only marginally across \
                R and is below 2 cm in all cases; only very small R has not converged after \
                100 000 epochs.",
        plan: Plan::Sweep(SweepPlan {
            preset: "fig8-position",
            fixed: POSITION_EVAL,
            key: "range_rad",
            values: R_VALUES,
            symbol: "R",
            unit: "rad",
            display_scale: 1.0,
        }),
    },
    Figure {
        id: "fig8b",
        title: "Position task: polynomial degree P",
        paper: "As for the height task: similar speed for every degree, more accuracy for \
                higher degrees.",
        plan: Plan::Sweep(SweepPlan {
            preset: "fig8-position",
            fixed: POSITION_EVAL,
            key: "degree",
            values: P_VALUES,
            symbol: "P",
            unit: "",
            display_scale: 1.0,
        }),
    },
    Figure {
        id: "fig8c",
        title: "Position task: number of joints m",
        paper: "Goal babbling succeeds for hyperredundant arms, up to 50 DOF, in 2-D position \
                control.",
        plan: Plan::Sweep(SweepPlan {
            preset: "fig8-position",
            fixed: POSITION_EVAL,
            key: "joints",
            values: &["3", "5", "10", "20", "50"],
            symbol: "m",
            unit: "",
            display_scale: 1.0,
        }),
    },
    Figure {
        id: "fig9",
        title: "10-DOF arm, 2-D position: target grid, reached grid, postures",
        paper: "The reached positions f(g(x*)) lie close to the target grid; the estimate uses \
                all degrees of freedom (Fig. 9).",
        plan: Plan::Snapshots(SnapshotPlan::Redundant),
    },
    Figure {
        id: "fig10a",
        title: "Humanoid, 3-D hand position: exploration range R",
        paper: "Higher exploration ranges cause a faster convergence, but higher residual \
                error (Fig. 10a); the curves and the converged errors have the same \
                characteristics as in the planar arm experiments.",
        plan: Plan::Sweep(SweepPlan {
            preset: "fig10-humanoid",
            fixed: HUMANOID_EVAL,
            key: "range_normalised",
            values: &["0.05", "0.1", "0.2", "0.5", "1.0"],
            symbol: "R",
            unit: "",
            display_scale: 1.0,
        }),
    },
    Figure {
        id: "fig10b",
        title: "Humanoid, 3-D hand position: polynomial degree P",
        paper: "More expressive regression models (higher order polynomials) reach more \
                accuracy, while the speed of convergence does not significantly differ; \
                already linear models (P = 1) yield performance errors around 1.5 cm inside \
                the cube of targets (Fig. 10b).",
        plan: Plan::Sweep(SweepPlan {
            preset: "fig10-humanoid",
            fixed: HUMANOID_EVAL,
            key: "degree",
            values: &["1", "2", "3", "4", "5"],
            symbol: "P",
            unit: "",
            display_scale: 1.0,
        }),
    },
    Figure {
        id: "fig11",
        title: "Humanoid: the estimate reaching the target cube's corners, and each joint's use",
        paper: "Several postures show how the inverse estimate reaches for the corners. All \
                relevant degrees of freedom are effectively used. Irrelevant degrees of \
                freedom (e.g., in the left arm) stay approximately fixed (Fig. 11).",
        plan: Plan::Reach,
    },
    Figure {
        id: "fig12a",
        title: "Position task, m = 3: Gaussian noise on the observed effector",
        paper: "Effector noise speeds up the initial bootstrapping; very high noise degrades \
                learning: the error rises for σ above 4 cm.",
        plan: Plan::Sweep(SweepPlan {
            preset: "fig8-position",
            fixed: POSITION_EVAL,
            key: "noise_effector_m",
            values: &["0.0", "0.01", "0.02", "0.04", "0.06", "0.08", "0.1"],
            symbol: "σ",
            unit: "cm",
            display_scale: 100.0,
        }),
    },
    Figure {
        id: "fig12b",
        title: "Position task, m = 3: Gaussian noise on the joint angles",
        paper: "Joint noise slows down the initial bootstrapping; the final error is very \
                stable and rises only slowly with the noise.",
        plan: Plan::Sweep(SweepPlan {
            preset: "fig8-position",
            fixed: POSITION_EVAL,
            key: "noise_joint_rad",
            values: &["0.0", "0.05", "0.1", "0.15", "0.2", "0.3"],
            symbol: "σ",
            unit: "rad",
            display_scale: 1.0,
        }),
    },
    Figure {
        id: "solvers",
        title: "Gradient solver against the exact weighted least-squares solver, position task",
        paper: "Not in the paper, which uses an online gradient step; the least-squares solver \
                minimises the same weighted error (eq. 13) exactly each epoch.",
        plan: Plan::Solvers(SweepPlan {
            preset: "fig8-position",
            fixed: POSITION_EVAL,
            key: "solver",
            values: &["gradient", "least-squares"],
            symbol: "solver",
            unit: "",
            display_scale: 1.0,
        }),
    },
    Figure {
        id: "conventions",
        title: "The paper's open conventions: variation amplitude and gradient scale",
        paper: "\"The values of A and b are chosen randomly, such that the disturbance of any \
                joint-angle never exceeds a range R within the bounded set of target positions \
                X*\" (eq. 16); \"adapted by gradient descent in the weighted command error as \
                defined in (14). We use a learning rate of 0.2.\" Neither says how the \
                disturbances spread below R or how the gradient is scaled.",
        plan: Plan::Conventions,
    },
    Figure {
        id: "online-batch",
        title: "Online against batch goal babbling: the error against the samples learned from",
        paper: "Rolf, Steil, Gienger (ICDL 2011): learning from every movement, online goal \
                babbling bootstraps the inverse kinematics of 20- to 50-DOF arms within a few \
                hundred movements, far sooner than batch goal babbling.",
        plan: Plan::Samples(&[
            SamplesPanel {
                name: "m = 5",
                preset: "fig8-position",
                fixed: &[&["joints=5"], POSITION_EVAL],
                series: &[
                    BATCH,
                    Series {
                        label: "online",
                        sets: &[ONLINE, &["exploration_sigma=0.1"]],
                    },
                ],
            },
            SamplesPanel {
                name: "m = 20",
                preset: "fig8-position",
                fixed: &[&["joints=20"], POSITION_EVAL],
                series: &[
                    BATCH,
                    Series {
                        label: "online",
                        sets: &[ONLINE, &["exploration_sigma=0.05"]],
                    },
                ],
            },
            SamplesPanel {
                name: "m = 50",
                preset: "fig8-position",
                fixed: &[&["joints=50"], POSITION_EVAL],
                series: &[
                    BATCH,
                    Series {
                        label: "online",
                        sets: &[ONLINE, &["exploration_sigma=0.02"]],
                    },
                ],
            },
            SamplesPanel {
                name: "humanoid",
                preset: "fig10-humanoid",
                fixed: &[HUMANOID_EVAL],
                series: &[
                    BATCH,
                    Series {
                        label: "online",
                        sets: &[ONLINE, HUMANOID_ONLINE],
                    },
                ],
            },
        ]),
    },
    Figure {
        id: "online-models",
        title: "Online goal babbling: the local linear map against the polynomial",
        paper: "Not in the papers: online goal babbling learns a local linear map (Rolf, Steil, \
                Gienger 2011); here the 2010 paper's polynomial learns online from the same \
                kind of movements, by a normalised gradient step per sample.",
        plan: Plan::Samples(&[
            SamplesPanel {
                name: "m = 5",
                preset: "fig8-position",
                fixed: &[&["learning=online", "joints=5"], LONG_ONLINE],
                series: &[
                    Series {
                        label: "local linear map",
                        sets: &[&["inverse_model=llm", "learning_rate=0.5"]],
                    },
                    Series {
                        label: "polynomial",
                        sets: &[&["inverse_model=polynomial", "learning_rate=0.01"]],
                    },
                ],
            },
            SamplesPanel {
                name: "m = 20",
                preset: "fig8-position",
                fixed: &[
                    &["learning=online", "joints=20", "exploration_sigma=0.05"],
                    LONG_ONLINE,
                ],
                series: &[
                    Series {
                        label: "local linear map",
                        sets: &[&["inverse_model=llm", "learning_rate=0.5"]],
                    },
                    Series {
                        label: "polynomial",
                        sets: &[&["inverse_model=polynomial", "learning_rate=0.01"]],
                    },
                ],
            },
        ]),
    },
    Figure {
        id: "online-goals",
        title: "Online goal babbling: goals chosen at random against goals chosen by their error",
        paper: "Not in the papers: competence-based goal selection (choosing goals where the \
                error is high) is expected to spend the movements where learning is needed, \
                and so to bootstrap at least as fast as uniformly random goals.",
        plan: Plan::Samples(&[
            SamplesPanel {
                name: "m = 20",
                preset: "fig8-position",
                fixed: &[ONLINE, &["joints=20", "exploration_sigma=0.05"]],
                series: &[
                    Series {
                        label: "random",
                        sets: &[&["goal_selection=random"]],
                    },
                    Series {
                        label: "error",
                        sets: &[&["goal_selection=error"]],
                    },
                ],
            },
            SamplesPanel {
                name: "humanoid",
                preset: "fig10-humanoid",
                fixed: &[ONLINE, HUMANOID_ONLINE],
                series: &[
                    Series {
                        label: "random",
                        sets: &[&["goal_selection=random"]],
                    },
                    Series {
                        label: "error",
                        sets: &[&["goal_selection=error"]],
                    },
                ],
            },
        ]),
    },
];

impl Figure {
    /// Whether this is one of online goal babbling's figures (`babble figure online`) rather
    /// than the 2010 paper's (`babble figure all`).
    pub fn is_online(&self) -> bool {
        matches!(self.plan, Plan::Samples(_))
    }
}

/// The online learner of the figures against samples: the description's η, and evaluations
/// often enough for a curve over its 50 000 samples.
const ONLINE: &[&str] = &[
    "learning=online",
    "learning_rate=0.5",
    "eval_every_samples=500",
];

/// The humanoid's online exploration and map: its 20 cm cube holds few prototypes of the
/// planar arm's 10 cm radius, so they are half as wide. The planar arms' σ falls with their
/// joints (0.1, 0.05, 0.02 rad for m = 5, 20, 50), each joint's perturbation adding up along
/// the arm.
const HUMANOID_ONLINE: &[&str] = &["exploration_sigma=0.05", "llm_radius_m=0.05"];

/// Online runs long enough for the polynomial's slower learning to show its end.
const LONG_ONLINE: &[&str] = &["samples=200000", "eval_every_samples=2000"];

/// The batch learner of a panel: its preset's keys, the 2010 algorithm.
const BATCH: Series = Series {
    label: "batch",
    sets: &[],
};

pub fn find(id: &str) -> Option<&'static Figure> {
    FIGURES.iter().find(|f| f.id == id)
}

pub fn ids() -> Vec<&'static str> {
    FIGURES.iter().map(|f| f.id).collect()
}
