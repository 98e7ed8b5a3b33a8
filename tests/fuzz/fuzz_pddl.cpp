// SPDX-License-Identifier: Apache-2.0
// libFuzzer target over the PDDL lexer and parser (domain and problem), the writer's
// round trip, the grounder (with a deadline) and the plan reader.
#include <cstddef>
#include <cstdint>

#include "fuzz_pddl_body.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > (1u << 16)) return 0;
    ts::pddl::fuzzPddlOne(data, size);
    return 0;
}
