#pragma once
// Scheduling priority of the calling thread. The live learner's threads run below the window's:
// on a machine whose cores the learner fills, the UI thread and the software rasteriser's
// threads would otherwise get a share of the CPU proportional to their number (a frame waiting
// behind two busy rollout threads), and an interactive window is what a user feels.
namespace es {

// The calling thread's nice value rises to `nice` (Linux schedules threads, not processes, so
// this leaves the rest of the process alone; threads it starts later inherit it). Returns false
// if the system refused; the thread then runs at its old priority, which is only slower, never
// wrong. The learner runs at kBackgroundNice; the window's picture thread lower still
// (ui/studio/picture_thread.cpp), since a late picture is shown from its last version.
inline constexpr int kBackgroundNice = 10;
bool run_calling_thread_in_background(int nice = kBackgroundNice);

// The calling thread's nice value (for tests).
int calling_thread_nice();

}  // namespace es
