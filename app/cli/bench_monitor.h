#pragma once
// `fieldlens bench` cases of the monitor: loading a game log into a timeline.
namespace fieldlens::cli::bench_monitor {

// Median ms to parse a log (unpacked in memory first) into a Timeline: the embedded
// sample, or the log named by $FIELDLENS_BENCH_LOG (e.g. the fixtures' game1_v6.rcg.gz).
double log_load();

}  // namespace fieldlens::cli::bench_monitor
