#pragma once
// Scheduling priority of the calling thread. The live learner's threads run below the window's:
// on a machine whose cores the learner fills, the UI thread and the software rasteriser's
// threads would otherwise get a share of the CPU proportional to their number (a frame waiting
// behind two busy rollout threads), and an interactive window is what a user feels.
namespace es {

// The calling thread's nice value rises to `nice` (Linux schedules threads, not processes, so
// this leaves the rest of the process alone; threads it starts later inherit it), and it is
// scheduled as a batch thread (SCHED_BATCH): woken, it waits for the running thread's slice to
// end instead of preempting it. The window's UI thread wakes the picture thread once a frame; as
// a normal thread at nice 15 it still took the UI thread's core at once, holding up the end of
// the frame 2-5 ms in one frame of ten (kernel 6.18, reacher, idle pace). Returns false if the
// system refused either; the thread then runs as it did, which is only slower, never wrong. The learner runs at
// kBackgroundNice; the window's picture thread lower still (ui/studio/picture_thread.cpp), since a late picture is
// shown from its last version.
inline constexpr int kBackgroundNice = 10;
bool run_calling_thread_in_background(int nice = kBackgroundNice);

// The calling thread's nice value and scheduling policy (for tests).
int calling_thread_nice();
int calling_thread_policy();

}  // namespace es
