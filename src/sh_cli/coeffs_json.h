// SH coefficient files (JSON): {"lmax": L, "window": "none"|"hann"|"lanczos", "convention": ...,
// "coefficients": [[r, g, b], ...]} with (L+1)^2 entries in index order l(l+1)+k. The window is
// already applied to the stored values. Written by `isd sh project`, read by `isd sh
// reconstruct` and the renderer.
#pragma once

#include <filesystem>
#include <string>

#include "sh/sh_coefficients.h"

namespace isd::sh_cli {

// The exact "convention" string written and required on read: data in another basis (e.g. with
// the Condon-Shortley phase) would silently flip signs, so it is rejected instead.
extern const char* const kConventionTag;

std::string coefficientsToJson(const sh::ShCoefficientsRGB& coefficients);
// Throws isd::Error(kBadEnvmap) with a message starting with `source_name` for malformed JSON, a
// missing or mistyped key, an unknown window or convention, a wrong count or a non-finite value.
sh::ShCoefficientsRGB coefficientsFromJson(const std::string& text, const std::string& source_name);

// File forms: write atomically (isd::io::writeFileAtomically); read throws kFileAccess for a
// missing/unreadable file and the errors above (naming the file) for bad content.
void writeCoefficientsFile(const std::filesystem::path& path, const sh::ShCoefficientsRGB& coefficients);
sh::ShCoefficientsRGB readCoefficientsFile(const std::filesystem::path& path);

}  // namespace isd::sh_cli
