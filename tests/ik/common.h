// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdio>
#include <cstdlib>

#include "robot/tiago.h"

namespace ts::test {

inline const robot::RobotModelPtr& tiago() {
    static robot::RobotModelPtr model = [] {
        auto m = robot::tiago::loadTiago(std::string(TS_SOURCE_DIR) + "/assets/tiago/tiago.urdf");
        if (!m) {
            std::fprintf(stderr, "%s\n", m.error().format().c_str());
            std::abort();
        }
        return *m;
    }();
    return model;
}

inline Eigen::VectorXd named(const char* name) {
    return *tiago()->namedConfiguration(name);
}

} // namespace ts::test
