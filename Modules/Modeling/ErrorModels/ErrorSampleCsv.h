#pragma once
// The raw training samples of the error models as CSV, so that what the polynomials were
// fitted on (bias by distance, gross errors) can be looked at outside the program.

#include <ostream>
#include <string_view>
#include <vector>

#include "Modules/Modeling/ErrorModels/PolynomialErrorModel.h"

namespace cuefusion {

/// The CSV header: scheme,quantity,measured_distance_m,measured_bearing_rad,error.
void writeErrorSampleCsvHeader(std::ostream& out);

/// One row per sample; `error` is measured - true in the quantity's SI unit (m or rad).
/// Numbers are written with 17 significant digits, so they read back bit for bit.
void writeErrorSampleCsvRows(std::ostream& out, std::string_view scheme, std::string_view quantity,
                             const std::vector<ErrorSample>& samples);

}  // namespace cuefusion
