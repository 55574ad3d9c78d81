// libFuzzer target: the trace CSV reader (issue 11). Any input either reads or raises TraceCsvError
// (a message naming the line, the field and the value); what reads must write back and read again
// to the same samples, byte for byte (the round trip the matrix outputs rely on). Anything else
// (another exception, a crash, a sanitizer report) is a finding: the target aborts.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>

#include "quadfault/plant/trace_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quadfault;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  plant::FlightResult first;
  try {
    first = plant::read_trace_csv(in, "fuzz.csv");
  } catch (const plant::TraceCsvError&) {
    return 0;  // rejected with a located message: the promised behaviour
  }
  try {
    std::ostringstream written;
    plant::write_trace_csv(written, first);
    std::istringstream again(written.str());
    const plant::FlightResult second = plant::read_trace_csv(again, "rewritten.csv");
    std::ostringstream rewritten;
    plant::write_trace_csv(rewritten, second);
    if (rewritten.str() != written.str() || second.trace.size() != first.trace.size()) {
      std::fprintf(stderr, "a trace that read does not survive write and read\n");
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "a trace that read does not read again once written: %s\n", e.what());
    std::abort();
  }
  return 0;
}
