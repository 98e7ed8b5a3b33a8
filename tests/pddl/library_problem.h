// SPDX-License-Identifier: Apache-2.0
#pragma once

// Generates library problems for tests/pddl/data/tiago-domain.pddl in the style of the
// thesis's experiment 7.1: n cubes on shelves, all to be put on one table, every base pose
// reachable from every other. With `hampered`, cubes share shelves and learned
// (block ...) facts say which cube blocks which.

#include <string>

namespace ts::pddl::testing {

inline std::string libraryProblem(int cubes, int shelves, bool hampered) {
    std::string s = "(define (problem library-" + std::to_string(cubes) + ")\n (:domain tiago)\n";
    s += " (:objects table";
    for (int i = 1; i <= shelves; ++i)
        s += " shelf" + std::to_string(i);
    for (int i = 1; i <= cubes; ++i)
        s += " cube" + std::to_string(i);
    s += " - object\n  gripper - arm\n  base_table";
    for (int i = 1; i <= shelves; ++i)
        s += " base_shelf" + std::to_string(i);
    s += " - base_pos\n ";
    for (int i = 1; i <= cubes; ++i)
        s += " pos_cube" + std::to_string(i) + " place" + std::to_string(i);
    s += " - arm_pos)\n (:init (arm_at up_pos) (free gripper) (base_at base_table)\n";
    std::vector<std::string> bases{"base_table"};
    for (int i = 1; i <= shelves; ++i)
        bases.push_back("base_shelf" + std::to_string(i));
    for (const auto& a : bases)
        for (const auto& b : bases)
            if (a != b) s += "  (base_path " + a + " " + b + ")\n";
    s += "  (base_close_to table base_table)\n";
    for (int i = 1; i <= shelves; ++i)
        s += "  (base_close_to shelf" + std::to_string(i) + " base_shelf" + std::to_string(i) +
             ")\n";
    for (int i = 1; i <= cubes; ++i) {
        const std::string c = "cube" + std::to_string(i);
        const std::string shelf = "shelf" + std::to_string((i - 1) % shelves + 1);
        s += "  (graspable " + c + ") (attached_to " + c + " " + shelf + ") (obj_at " + c +
             " pos_" + c + ") (free_pos table place" + std::to_string(i) + ")\n";
        // In a hampered library the cube in front (next index on the same shelf) blocks.
        const int front = i + shelves;
        if (hampered && front <= cubes)
            s += "  (block cube" + std::to_string(front) + " " + c + " pos_cube" +
                 std::to_string(front) + " pos_" + c + ")\n";
    }
    s += " )\n (:goal (and";
    for (int i = 1; i <= cubes; ++i)
        s += " (attached_to cube" + std::to_string(i) + " table)";
    s += ")))\n";
    return s;
}

} // namespace ts::pddl::testing
