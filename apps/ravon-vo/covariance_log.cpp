#include "covariance_log.hpp"

#include <cstdio>

namespace ravon::apps {

hal::Result<CovarianceLog> CovarianceLog::open(const std::filesystem::path& file) {
  CovarianceLog log;
  log.out_.open(file);
  if (!log.out_) return hal::make_error(hal::ErrorCode::kIo, file.string() + ": cannot open for writing");
  log.out_ << "# t_s, then the upper triangle of the covariance of (x y z rx ry rz), row by row\n";
  return log;
}

void CovarianceLog::write(std::int64_t t_ns, const Eigen::Matrix<double, 6, 6>& covariance) {
  char field[32];
  std::snprintf(field, sizeof field, "%.9f", static_cast<double>(t_ns) * 1e-9);
  out_ << field;
  for (int r = 0; r < 6; ++r) {
    for (int c = r; c < 6; ++c) {
      std::snprintf(field, sizeof field, " %.6e", covariance(r, c));
      out_ << field;
    }
  }
  out_ << '\n';
}

bool CovarianceLog::close() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  return ok && static_cast<bool>(out_);
}

}  // namespace ravon::apps
