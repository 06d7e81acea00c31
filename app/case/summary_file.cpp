#include "app/case/summary_file.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "app/case/input_error.h"

namespace droplab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One JSON value at a time; numbers and strings are kept, nested objects of numbers are
// collected by name.
class Parser {
 public:
  Parser(std::string text, std::string path) : s_(std::move(text)), path_(std::move(path)) {}

  SummaryFile Read() {
    SummaryFile out;
    Expect('{');
    if (Peek() == '}') Fail("an empty summary");
    for (;;) {
      const std::string key = String();
      Expect(':');
      if (Peek() == '{') {
        auto& members = out.objects[key];
        ++at_;
        if (Peek() == '}') {
          ++at_;
        } else {
          for (;;) {
            const std::string name = String();
            Expect(':');
            if (Peek() == '"') {
              String();  // equilibrium_window.meaning
              members.emplace_back(name, kNaN);
            } else {
              members.emplace_back(name, Number());
            }
            if (Peek() == '}') {
              ++at_;
              break;
            }
            Expect(',');
          }
        }
      } else if (Peek() == '"') {
        const std::string v = String();
        if (key == "status") out.status = v;
        if (key == "message") out.message = v;
      } else {
        const double v = Number();
        if (key == "wall_time") out.wall_time = v;
      }
      if (Peek() == '}') break;
      Expect(',');
    }
    return out;
  }

 private:
  char Peek() {
    while (at_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[at_]))) ++at_;
    if (at_ >= s_.size()) Fail("the file ends early");
    return s_[at_];
  }
  void Expect(char c) {
    if (Peek() != c) Fail(std::string("expected '") + c + "'");
    ++at_;
  }
  std::string String() {
    Expect('"');
    std::string v;
    while (at_ < s_.size() && s_[at_] != '"') {
      if (s_[at_] == '\\' && at_ + 1 < s_.size()) {
        const char e = s_[++at_];
        v += e == 'n' ? '\n' : e == 't' ? '\t' : e;  // \uXXXX is not written by WriteSummary
      } else {
        v += s_[at_];
      }
      ++at_;
    }
    Expect('"');
    return v;
  }
  double Number() {
    Peek();
    for (const char* word : {"null", "true", "false"})
      if (s_.compare(at_, std::char_traits<char>::length(word), word) == 0) {
        at_ += std::char_traits<char>::length(word);
        return word[0] == 't' ? 1 : word[0] == 'f' ? 0 : kNaN;
      }
    const char* begin = s_.c_str() + at_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) Fail("expected a number");
    at_ += static_cast<size_t>(end - begin);
    return v;
  }
  [[noreturn]] void Fail(const std::string& what) {
    size_t line = 1;
    for (size_t k = 0; k < at_ && k < s_.size(); ++k) line += s_[k] == '\n';
    throw InputError(path_ + ":" + std::to_string(line) + ": " + what);
  }

  std::string s_, path_;
  size_t at_ = 0;
};

}  // namespace

double SummaryFile::Get(const std::string& object, const std::string& name) const {
  const auto it = objects.find(object);
  if (it == objects.end()) return kNaN;
  for (const auto& [n, v] : it->second)
    if (n == name) return v;
  return kNaN;
}

double SummaryFile::Measured(const std::string& q) const {
  const auto over = objects.find("over_run");
  if (over != objects.end())
    for (const auto& [n, v] : over->second)
      if (n == q) return v;
  return Get("equilibrium", q);
}

SummaryFile ReadSummaryFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the run's summary");
  std::ostringstream text;
  text << in.rdbuf();
  return Parser(text.str(), path).Read();
}

}  // namespace droplab
