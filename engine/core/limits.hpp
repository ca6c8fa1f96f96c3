#pragma once
// Every cap on what a user may ask for, in one place (the README's "Limits" table lists them).
// A cap exists where a bigger number would not give a bigger experiment but a hang, an
// allocation failure or a crash: past it, input is rejected with a message naming the cap.
#include <cstddef>
#include <cstdint>

namespace es::limits {

// Threads: a pool never starts more workers than this (--threads, presets, session files).
inline constexpr int kMaxThreads = 256;

// Learning runs (ExperimentConfig).
inline constexpr int kMaxIterations = 100000;
// Four samples at least: the k-nearest-neighbour outcome entropy (k = 3) needs k + 1, and a
// Gaussian fit of 2-D outcomes to two samples has no volume (entropy -inf in every row).
inline constexpr int kMinSamples = 4;
inline constexpr int kMaxSamples = 10000;
inline constexpr int kMaxTrials = 1000;
inline constexpr int kMaxFeatures = 100;  // RBF centres K of eq. 7
// Policy parameters (the reacher's links x (basis + 1)). MORE fits a full quadratic of
// 1 + D + D(D+1)/2 coefficients (a P x P normal matrix): D = 60 gives P = 1891, 28 MB and a second
// per update; D = 1020 would ask for terabytes.
inline constexpr int kMaxParameterDim = 200;
inline constexpr int kMaxMoreParameterDim = 60;
// eq. 7's grid: coarser grids cannot resolve the RBF features (measured on the reacher, 2 x 20
// iterations: 12 of 40 updates fell back to REPS at 12 cells, 1 at 24, none at 32; table tennis's
// landing speed: 10 of 10 at 8, none at 32); finer ones cost K x cells per Newton step for no gain.
inline constexpr int kMinCells2d = 32, kMaxCells2d = 256;
inline constexpr int kMinCells1d = 32, kMaxCells1d = 65536;
inline constexpr int kMaxMorePool = 20000;
// beta in the paper's units (times the task's beta_unit, at most 1e3, in the dual); the paper's
// largest is 1e4. On the reacher the dual converged up to beta = 1e14 and failed at 1e20.
inline constexpr double kMaxBeta = 1e8;
// The KL bound (nats). REPS and Empowered Skills also need epsilon < log(samples); MORE's updates
// started failing at 1e6.
inline constexpr double kMaxEpsilon = 100.0;
inline constexpr double kMaxDomainMargin = 100.0;
inline constexpr double kMaxMoreH0 = 1e4;  // |more_h0|, nats (a 30-D policy's entropy is of order 100)
inline constexpr double kMaxMoreRidge = 1e6;
// Feedback weight alpha (reward units), |alpha| at most this.
inline constexpr double kMaxAlpha = 1e9;

// Files read as input: presets (run and table) and session files, and each file of a run
// directory read by export and figures. Anything larger is refused before it is parsed.
inline constexpr std::uintmax_t kMaxPresetBytes = 4u << 20;      // 4 MiB
inline constexpr std::uintmax_t kMaxSessionBytes = 256u << 20;   // 256 MiB
inline constexpr std::uintmax_t kMaxRunFileBytes = 1024u << 20;  // 1 GiB

// Images: export --size and gui --size, per side.
inline constexpr int kMaxImageSide = 8192;
inline constexpr int kMinExportSide = 16;
inline constexpr int kMinWindowWidth = 320, kMinWindowHeight = 240;

// Reacher task options.
inline constexpr int kMaxReacherLinks = 20;
inline constexpr int kMaxReacherBasis = 50;
inline constexpr int kMaxReacherSteps = 10000;
inline constexpr int kMaxReacherObstacles = 100;
inline constexpr int kMaxZoneCells = 16;  // zone_cells^2 + 1 classes
// Table tennis task options.
inline constexpr int kMaxDmpBasis = 100;

// Session files: the human-feedback log, refitted by Newton's method at every ranking; its cost
// grows with events x shown^2 x features^2, which these keep to seconds at worst.
inline constexpr int kMaxFeedbackLattice = 16;  // lattice^2 RBFs in 2-D (the app uses 8)
inline constexpr int kMaxFeedbackEvents = 1000;
inline constexpr int kMaxRankedSamples = 10;  // outcomes shown in one ranking event (the app: 5..10)

// Skill libraries (engine/library): 100 iterations of the largest sample count; a library of that
// size is a few hundred MiB of JSON, read within kMaxRunFileBytes.
inline constexpr int kMaxLibrarySkills = 100 * kMaxSamples;
// `select`: rollouts of the refining search per target, and targets of one batch.
inline constexpr int kMaxRefineRollouts = 100000;
inline constexpr int kMaxSelectTargets = 100000;
// ... and rollouts of one batch, targets x (1 + refine): about 3 hours of table tennis on 2 cores.
inline constexpr long long kMaxSelectRollouts = 10000000;
// `rally`: rallies of one match, and the opponent's memory.
inline constexpr int kMaxRallies = 1000000;
inline constexpr int kMaxOpponentMemory = 10000;

}  // namespace es::limits
