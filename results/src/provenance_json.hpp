#pragma once
// The provenance keys of the JSON writers and readers (provenance.hpp).

#include <string>

#include "json_reader.hpp"
#include "vleader/results/provenance.hpp"

namespace vleader::results_detail {

/// Adds `format_version` and `provenance` to a file's top-level object.
void addProvenance(json& j, const Provenance& p);

/// Refuses a file whose `format_version` is newer than kResultFormatVersion (absent: accepted).
void checkFormatVersion(const json& j, const std::string& file);

/// The `provenance` object of a file's top-level object (format_version checked).
Provenance provenanceOf(const json& j, const std::string& file);

}  // namespace vleader::results_detail
