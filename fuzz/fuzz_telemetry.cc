// libFuzzer target: the telemetry reader (CSV). Bad input may only throw std::invalid_argument.
#include <stdexcept>

#include "aibo/validation/lap_log.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    wearlab::aibo::read_telemetry(wearlab::fuzz::scratch_file(data, size, "telemetry.csv"));
  } catch (const std::invalid_argument&) {}
  return 0;
}
