// The --threads option of the commands that run one simulation (run, prepare, verify).
//
// Default: one thread, or OMP_NUM_THREADS when it is set. OpenMP's own default (every core)
// is the wrong one here: each step enters several parallel loops, and when another process
// holds one of the two cores every loop waits for the descheduled thread. Measured on this
// machine (dem2d prepare, 3850 grains, 266,600 steps, the other core busy): 31.6 s on one
// thread, 495.7 s on two. Two threads pay only for large scenes on otherwise free cores;
// several independent runs (dem2d reproduce --jobs N) use the cores better.
#pragma once

namespace CLI { class App; }

namespace dem2d::cli {

// Adds --threads to sub, storing into threads (initialised to the default above).
void add_threads_option(CLI::App* sub, int& threads);

// Sets the OpenMP thread count; throws InputError for threads < 1.
void apply_threads(int threads);

}  // namespace dem2d::cli
