#pragma once
/// The files the pages are made of, embedded into the binary at build time (src/view/
/// embed_assets.cmake): web/viewer.html, viewer.js and viewer.css, and three.js's module build
/// from web/package-lock.json's pinned version when the viewer is enabled (WEARLAB_VIEWER).

#include <string_view>

namespace wearlab::view {

/// True when three.js was bundled at build time (CMake option WEARLAB_VIEWER found npm).
bool viewer_bundled();

/// three.js's build/three.module.min.js; empty when not bundled.
std::string_view three_module_js();

/// The version of three.js bundled ("" when not bundled).
std::string_view three_version();

/// web/viewer.html: the page, with {{TITLE}}, {{CSS}}, {{DATA}}, {{THREE}} and {{VIEWER}}.
std::string_view viewer_html_template();

/// web/viewer.js: the page's script (an ES module that takes three.js as an argument).
std::string_view viewer_js();

/// web/viewer.css: the page's style.
std::string_view viewer_css();

}  // namespace wearlab::view
