// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "toon/face/face.h"

namespace facegen {

// Writes a shaded picture of the face's objects at the given positions (per object, #V) as PNG,
// seen from the front turned by `yaw` radians about the vertical axis.
bool writePreview(const toon::face::Face& face, const std::vector<std::vector<glm::vec3>>& positions,
                  const std::string& path, int size, float yaw);

}  // namespace facegen
