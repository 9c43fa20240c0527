// The chat page's files, embedded at build time by cmake/embed_page.cmake from engine/web/page
// (index.html, app.css, and src/serve.js bundled with three.js by esbuild).
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

namespace toon::web {

std::string pageHtml();
std::string pageStyle();
std::string pageScript();  // empty where node_modules was missing at build time

}  // namespace toon::web
