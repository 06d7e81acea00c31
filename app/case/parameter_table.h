#pragma once
// Every key a case file may hold, declared once, with its type, unit, default, allowed range and
// meaning, and where its value lives in a Case. The case loader reads and checks files through
// this table, `droplab keys` prints it (cases/README.md), and the Parameters panel draws its
// sliders from the keys that have a widget. Adding a parameter is one entry in case_keys.cpp,
// in its section.
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "engine/params.h"

namespace droplab {

class Solver;

// How far a case is run and how it is written: the run's settings, which the solver does not
// need (Params holds the physics it steps).
struct RunSettings {
  double t_end = 0;                   // time.end, s
  double output_interval = 0;         // time.output_interval, s: the rows of series.csv
  double equilibrium_fraction = 0.2;  // the last part of the run averaged as "equilibrium"
};

// A case as loaded: the engine's parameters and what only the application uses.
struct Case {
  std::string path;
  std::string name;  // file name without folder and extension
  Params params;
  RunSettings run;
  double memory_limit_bytes = 0;  // limits.memory_gb: a case estimated above it is refused
  bool vtk = false;               // output.vtk: VTK files at every output row (vtk_file.h)
  // surface.advancing_angle, surface.receding_angle: the window of every wall that gives none of
  // its own (NaN: its static angle); the loader copies them into Params::walls.
  double advancing_angle_deg = std::numeric_limits<double>::quiet_NaN();
  double receding_angle_deg = std::numeric_limits<double>::quiet_NaN();
};

enum class KeyType { kNumber, kInteger, kBool, kString };
const char* KeyTypeName(KeyType t);  // "number", "integer", "boolean", "string"
using KeyValue = std::variant<double, long, bool, std::string>;

// The numbers a key accepts: between min and max, each end open or closed.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;
  bool Contains(double v) const;
  bool Bounded() const;  // not the whole real line
  // "a positive number", "a number >= 0", "a number in (0, 180)": for messages and the table.
  std::string Text(const std::string& noun = "number") const;
};
Range Positive();
Range AtLeast(double min);
Range Open(double min, double max);
Range Closed(double min, double max);

// How the Parameters panel shows a key: a slider from min to max in shown units.
struct Widget {
  std::string label;
  float min = 0, max = 1;
  double scale = 1;    // shown value = the key's value (SI) * scale
  std::string format;  // printf format with the unit, e.g. "%.0f deg"
};

enum class Need { kOptional, kRequired, kWithTable };  // kWithTable: required in its table

struct Key {
  std::string path;  // dotted; "[]" marks an element of an array of tables
  KeyType type = KeyType::kNumber;
  std::string unit;
  std::string meaning;
  Need need = Need::kOptional;
  Range range;                       // numbers and integers
  std::vector<std::string> choices;  // strings with a fixed set of values
  // Shown as the default instead of the value a Case starts with, when the default depends on
  // other keys or the need on other values ("10 v_max", "required for a circle").
  std::string default_text;
  // Where the value lives; `element` is the index in its array of tables (0 for other keys).
  // A setter may throw std::invalid_argument with what was expected (an unknown phase name).
  std::function<KeyValue(const Case&, int element)> get;
  std::function<void(Case&, int element, const KeyValue&)> set;
  // Applies a new value to the parameters of a running simulation, with what the change takes
  // along by the rules between keys (a static angle moved past a window's end moves it), for
  // Solver::SetParams between steps (ApplyLive); empty for keys whose change needs the case
  // built again from time 0.
  std::function<void(Params&, double)> live;
  std::optional<Widget> widget;  // shown in the Parameters panel
  // When the widget is shown, for the case as loaded; empty: always.
  std::function<bool(const Params&)> shown;

  std::string DefaultText() const;  // "required", the default value, or default_text
  // What it accepts, as the table says: "a number in (0, 180)", "\"angle\", \"force\"", or ""
  // for a number of any value, a boolean or a free string.
  std::string AcceptsText() const;
  std::string array() const;  // "fill" for "fill[].radius", else ""
};

const std::vector<Key>& CaseKeys();
const Key* FindKey(const std::string& path);
// Sets live key `key` of a running simulation to `value` (in its unit), between steps: the one
// path by which a case changes while it runs (the window, sessions, the engine thread).
void ApplyLive(Solver& solver, const Key& key, double value);
// The value of the number key at a dotted path as --set writes it (`surface.sigma`,
// `events.0.peak_speed`: an element of an array of tables by its index); nothing for a path
// that names no number key, or an element the case does not have.
std::optional<double> NumberAt(const Case& c, const std::string& dotted);
// The same for a key of any type: nothing for a path that names no key, or an element the case
// does not have.
std::optional<KeyValue> ValueAt(const Case& c, const std::string& dotted);
// The table as Markdown.
std::string CaseKeysMarkdown();
// A value as a case file writes it: 1.5, true, "normal".
std::string ShowValue(const KeyValue& v);
// A number as the table, messages and panels show it: six significant digits.
std::string ShowNumber(double v);
// The elements of an array of tables ("phases", "fill", "events"): how many a case has, and
// giving it that many.
int ArraySize(const Params& p, const std::string& array);
void ResizeArray(Params& p, const std::string& array, int count);

}  // namespace droplab
