#pragma once
// `fieldlens bench analyse_corpus`: `fieldlens analyse` over a folder of logs from one process.
namespace fieldlens::cli::bench_analyse {

// Median ms of the whole analysis (read, shots, calibration, JSON) of the logs in
// $FIELDLENS_BENCH_CORPUS (e.g. the fixtures' corpus/), with $FIELDLENS_BENCH_JOBS jobs (default:
// one per core); the parts (loads alone, shots alone, calibration alone) on stderr.
double analyse_corpus();

}  // namespace fieldlens::cli::bench_analyse
