#pragma once
// The built-in benchmarks of `fieldlens bench`: a table of name -> a function returning its
// median in ms. To add one, write the function (e.g. in bench_<area>.cpp) and add one line
// to the table in bench_registry.cpp.
#include <functional>
#include <string>
#include <vector>

namespace fieldlens::cli {

struct BenchCase {
  std::string name;         // what `fieldlens bench NAME` selects
  std::string description;  // one line for the listing
  std::function<double()> median_ms;
};

const std::vector<BenchCase>& bench_cases();

// The median wall time of `repetitions` calls of `body` (after one warm-up call), in ms.
double median_ms(int repetitions, const std::function<void()>& body);
// CPU time of the whole process (all threads: llvmpipe's and the loader's too) so far, in ms.
double process_cpu_ms();

}  // namespace fieldlens::cli
