// The checkpoint's tables of parameters, stored with named columns: the pair parameters
// (one row per material pair) and the walls (one row per wall: its motion state and its
// contact parameters). Each 2D dataset carries a string attribute "columns" = "kn,ks,...",
// as the series do (io/h5_file.hpp), and is read back by name, so a checkpoint whose columns
// are not the ones this build writes is refused instead of read into the wrong fields. The
// contact parameters' columns are the rows of contact/contact_param_table.cpp.
#pragma once
#include "io/h5_file.hpp"
#include "world/world.hpp"
#include <string>
#include <utility>
#include <vector>

namespace dem2d {

struct NamedRows {
  std::vector<std::string> columns;
  std::vector<double> values;  // row-major, columns.size() values per row

  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  // Appends one row; the first row sets the columns and every later row must name the same.
  void add_row(const std::vector<std::pair<std::string, double>>& row);
  // Throws InputError when the column is not there.
  double at(std::size_t row, const std::string& column) const;
};

// Writes the rows as a [rows x columns] dataset with the attribute "columns".
void write_named_rows(h5::File& f, const std::string& path, const NamedRows& t);
// Reads a dataset written by write_named_rows. Refuses (InputError naming the file, the
// dataset, and the columns missing and not known) a dataset without the attribute, or whose
// column names are not `expected`, in any order, each once.
NamedRows read_named_rows(const h5::File& f, const std::string& path, const std::vector<std::string>& expected);

// One row per ContactParams, one column per row of the contact parameter table.
NamedRows contact_param_rows(const std::vector<ContactParams>& ps);
// The contact parameters of one row, each read by its key.
ContactParams contact_params_at(const NamedRows& t, std::size_t row);

// One row per wall of w: what a resumed step reads of the wall (positions, motion, servo,
// work, contact parameters, reference positions of the neighbour skin).
NamedRows wall_rows(const World& w);
// Sets w's walls (as many as t has rows) from a table read back by name.
void set_walls(World& w, const NamedRows& t);

}  // namespace dem2d
