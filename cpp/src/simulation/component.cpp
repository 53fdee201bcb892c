#include "floatdock/simulation/component.hpp"

#include <algorithm>
#include <string>

#include "floatdock/core/errors.hpp"

namespace floatdock::simulation {

void Component::restore(const std::vector<double>& values) {
  if (!values.empty()) {
    throw InputError("saved " + std::string(name()) + ": " + std::to_string(values.size()) +
                     " values; expected none (this component saves nothing)");
  }
}

void PatternBuilder::add_block(int row_begin, int row_end, int column_begin, int column_end) {
  for (int c = column_begin; c < column_end; ++c) {
    for (int r = row_begin; r < row_end; ++r) add(r, c);
  }
}

void PatternBuilder::compress(std::vector<int>& column_starts, std::vector<int>& row_indices) {
  column_starts.assign(1, 0);
  row_indices.clear();
  for (auto& column : columns_) {
    std::sort(column.begin(), column.end());
    column.erase(std::unique(column.begin(), column.end()), column.end());
    row_indices.insert(row_indices.end(), column.begin(), column.end());
    column_starts.push_back(static_cast<int>(row_indices.size()));
  }
}

}  // namespace floatdock::simulation
