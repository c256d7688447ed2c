// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The web front-end of `tiltrotor report`, bundled at build time from web/src/ (three.js, uPlot) and
// compiled into the CLI (cmake/ReportBundle.cmake writes report_bundle.cpp). Only in builds with
// TILTROTOR_BUILD_REPORT=ON (then TILTROTOR_HAVE_REPORT is defined).
#include <string>

namespace tiltrotor::cli {

std::string ReportBundleJs();   ///< the minified JavaScript, "</script" escaped
std::string ReportBundleCss();  ///< the stylesheet

}  // namespace tiltrotor::cli
