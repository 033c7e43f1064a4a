// Categorical studies as one matrix: a sweep whose studies vary only named values (control.safety
// {none, barrier}, control.collision {gaussian, mps}, ...) over many scenarios reads best as one table,
// rows the scenarios and columns every method x value combination, each cell saying whether that run
// collided, stalled or came through. Heat maps of two-by-two grids would say the same thing 26 times.
#pragma once

#include <string>
#include <vector>

#include "report/sweep_data.h"

namespace polywall::report {

// The results.csv column of the robots not past the obstacles at the last step (metrics.json's behind).
inline constexpr const char* kColBehind = "behind.robots";

// A study the matrix shows: at least one axis varies, and every axis that varies is a list of names or
// objects (a labelled axis), not numbers.
bool categorical(const SweepStudy& study);

// One matrix: the categorical studies that share the same labelled axes (same paths, same order; a
// contender axis is not one of them, its contenders are groups).
struct SweepMatrix {
  std::string slice;                             // "path = label" when this is one slice of a wider one
  std::vector<std::string> axes;                 // the labelled axes' paths, in the studies' order
  std::vector<std::vector<std::string>> labels;  // per axis, its values' labels (first seen first)
  // The runs' methods, or contenders where a study names them (SweepRow::label), in plan order of first
  // appearance, and the method of each.
  std::vector<std::string> groups;
  std::vector<Method> group_methods;
  bool by_contender = false;           // some group is a contender's: the header says "contender"
  std::vector<std::string> scenarios;  // the rows, in plan order of first appearance
  // scenarios x columns; nullptr where the sweep has no such run. A column is a group and one label per
  // axis: group slowest, then the axes in order, the last fastest (column_of).
  std::vector<const SweepRow*> cells;

  size_t columns() const;
  const SweepRow* at(size_t scenario, size_t column) const { return cells[scenario * columns() + column]; }
};

// The matrices of a sweep's categorical studies, in plan order of their first study.
std::vector<SweepMatrix> sweep_matrices(const SweepData& sweep);

// A table holds at most this many columns: cells of a dozen characters at the matrix's type size, 8 of
// them beside the scenario names fill a 1400-pixel page (16 took 2211 pixels).
inline constexpr size_t kMatrixColumns = 8;

// The matrix as tables narrow enough to read: itself when it has kMatrixColumns or fewer columns; else one
// table per method, then one per label of its last axis (that axis fixed), until each fits. `slice` names
// what each table fixes ("polygon_wall, control.liveness = none"), in that order.
std::vector<SweepMatrix> readable_slices(const SweepMatrix& matrix);

// What one cell says.
enum class CellState { missing, diverged, collision_free, collided, stalled, collided_and_stalled };
CellState cell_state(const SweepRow* row);

// The matrix as an HTML table with a legend and, per column, how many scenarios came through.
std::string sweep_matrix_html(const SweepMatrix& matrix);

}  // namespace polywall::report
