#include "Modules/Modeling/ErrorModels/ErrorSampleCsv.h"

#include <cstdio>

namespace cuefusion {

void writeErrorSampleCsvHeader(std::ostream& out) {
  out << "scheme,quantity,measured_distance_m,measured_bearing_rad,error\n";
}

void writeErrorSampleCsvRows(std::ostream& out, std::string_view scheme, std::string_view quantity,
                             const std::vector<ErrorSample>& samples) {
  // %.17g reads back exactly, without changing the caller's stream precision.
  char numbers[128];
  for (const auto& s : samples) {
    std::snprintf(numbers, sizeof numbers, "%.17g,%.17g,%.17g", s.distance_m, s.bearing_rad,
                  s.error);
    out << scheme << ',' << quantity << ',' << numbers << '\n';
  }
}

}  // namespace cuefusion
