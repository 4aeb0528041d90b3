// The centre candidates of expansion sampling (sampling/ExpansionSampling.cpp): the tree's
// points in a random order, packed by coordinate in single precision, and the nearest of a
// window of consecutive rows to a target.
//
// Expansion sampling steps from the nearest of a few random tree vertices toward a uniform
// draw. Drawing each candidate at random costs a random number and, in a graph of
// thousands of 14-DOF vertices, cache misses; a window of consecutive rows of the
// shuffled points is as random a subset, costs one random number, and its distances are a
// scan of contiguous memory with the rows in vector lanes. Single precision only ranks
// the candidates: the caller measures the chosen one exactly.
//
// Plain arrays of length n (no OMPL types), as jit/LensRegion.h.
#pragma once

#include <cstddef>
#include <vector>

namespace jitstar::planner::sampling {

class CentreWindow {
 public:
  /** Starts over with `rows` points of `dimension` coordinates. */
  void reset(std::size_t rows, std::size_t dimension);
  /** Sets row r to the point x (dimension coordinates). */
  void setRow(std::size_t r, const double* x);
  std::size_t rows() const { return rows_; }

  /** The row nearest to x (squared Euclidean distance in single precision; the first of
   *  equals) among the `count` rows from `first` on, wrapping around after the last row.
   *  Requires 0 < count <= rows() and first < rows(). */
  std::size_t nearest(const double* x, std::size_t first, std::size_t count) const;

 private:
  std::size_t rows_{0};
  std::size_t dimension_{0};
  /** Coordinate i of row r at i * rows_ + r. */
  std::vector<float> columns_;
  /** The window's distances (scratch). */
  mutable std::vector<float> distances_;
};

}  // namespace jitstar::planner::sampling
