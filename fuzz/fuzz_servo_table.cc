// libFuzzer target: the servo table reader (servos.toml). Bad input may only throw
// std::invalid_argument.
#include <stdexcept>

#include "fuzz_support.h"
#include "wear/servo_params.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    wearlab::wear::parse_servo_table(wearlab::fuzz::as_text(data, size), "fuzz.toml");
  } catch (const std::invalid_argument&) {}
  return 0;
}
