// Rows of the t,q1..qN CSVs the tool writes (plan's output, path's output): numbers in their
// shortest form that reads back exactly, so finite differences of the file are those of the plan.
#pragma once

#include <Eigen/Core>
#include <charconv>
#include <ostream>

namespace mrtsltp::io {

inline void write_number(std::ostream& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.write(buffer, result.ptr - buffer);
}

inline void write_row(std::ostream& out, double t, const Eigen::Ref<const Eigen::VectorXd>& q) {
  write_number(out, t);
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    out.put(',');
    write_number(out, q[j]);
  }
  out.put('\n');
}

}  // namespace mrtsltp::io
