#include "sampling/CentreWindow.h"

#include <algorithm>

namespace jitstar::planner::sampling {

void CentreWindow::reset(std::size_t rows, std::size_t dimension) {
  rows_ = rows;
  dimension_ = dimension;
  columns_.resize(rows * dimension);
}

void CentreWindow::setRow(std::size_t r, const double* x) {
  for (std::size_t i = 0; i < dimension_; ++i) columns_[i * rows_ + r] = static_cast<float>(x[i]);
}

std::size_t CentreWindow::nearest(const double* x, std::size_t first, std::size_t count) const {
  distances_.assign(count, 0.0F);
  float* d = distances_.data();
  // The window is rows [first, first + head) and then [0, count - head).
  const std::size_t head = std::min(count, rows_ - first);
  for (std::size_t i = 0; i < dimension_; ++i) {
    const auto xi = static_cast<float>(x[i]);
    const float* column = columns_.data() + i * rows_;
    const float* tail = column;
    column += first;
    for (std::size_t k = 0; k < head; ++k) {
      const float diff = xi - column[k];
      d[k] += diff * diff;
    }
    for (std::size_t k = head; k < count; ++k) {
      const float diff = xi - tail[k - head];
      d[k] += diff * diff;
    }
  }
  const std::size_t best =
      static_cast<std::size_t>(std::min_element(d, d + count) - d);  // the first of equals
  return best < head ? first + best : best - head;
}

}  // namespace jitstar::planner::sampling
