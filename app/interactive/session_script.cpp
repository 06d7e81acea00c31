#include "app/interactive/session_script.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace droplab {
namespace {

std::vector<std::string> Split(const std::string& text, const std::string& where) {
  std::vector<std::string> words;
  for (size_t i = 0; i < text.size();) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
    } else if (text[i] == '#') {
      break;
    } else if (text[i] == '"') {
      const size_t end = text.find('"', i + 1);
      if (end == std::string::npos) throw InputError(where + "unclosed quote");
      words.push_back(text.substr(i + 1, end - i - 1));
      i = end + 1;
    } else {
      size_t end = i;
      while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
      words.push_back(text.substr(i, end - i));
      i = end;
    }
  }
  return words;
}

bool Number(const std::string& text, double& v) {
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(v);
}

// Where a line is wrong: throws InputError(where + what).
[[noreturn]] void Fail(const std::string& where, const std::string& what) {
  throw InputError(where + what);
}
void Need(bool ok, const std::string& where, const char* form) {
  if (!ok) Fail(where, std::string("expected: ") + form);
}

// `wait t=SECONDS | frames=N | steady`
WaitCommand ParseWait(const std::vector<std::string>& w, const std::string& where) {
  const size_t n = w.size();
  const char* form = "wait t=SECONDS | wait frames=N | wait steady";
  Need(n == 2, where, form);
  WaitCommand c;
  c.text = w[1];
  if (w[1] == "steady") return c;
  if (w[1].rfind("t=", 0) == 0) {
    c.until = WaitCommand::kTime;
    if (!Number(w[1].substr(2), c.time) || c.time < 0)
      Fail(where, "wait t=: expected a time >= 0 in seconds, got " + w[1].substr(2));
    return c;
  }
  if (w[1].rfind("frames=", 0) == 0) {
    const std::string count = w[1].substr(7);
    char* end = nullptr;
    c.until = WaitCommand::kFrames;
    c.frames = std::strtol(count.c_str(), &end, 10);
    if (count.empty() || *end != '\0' || c.frames < 0 || c.frames > kMaxWaitFrames)
      Fail(where, "wait frames=: expected a whole number from 0 to " +
                      std::to_string(kMaxWaitFrames) + ", got " + count);
    return c;
  }
  Fail(where, std::string("expected: ") + form);
}

// `expect NAME OP VALUE`
ExpectCommand ParseExpect(const std::vector<std::string>& w, const std::string& where) {
  const size_t n = w.size();
  Need(n == 4, where, "expect \"LABEL\" == VALUE, or expect NAME OP VALUE");
  ExpectCommand c;
  c.name = w[1];
  c.op_text = w[2];
  c.value = w[3];
  static const std::pair<const char*, ExpectCommand::Op> kOps[] = {
      {"==", ExpectCommand::kEqual},
      {"<", ExpectCommand::kLess},
      {">", ExpectCommand::kGreater},
      {"<=", ExpectCommand::kLessOrEqual},
      {">=", ExpectCommand::kGreaterOrEqual}};
  bool known = false;
  for (const auto& [text, op] : kOps)
    if (c.op_text == text) c.op = op, known = true;
  if (!known) Fail(where, "unknown comparison " + c.op_text + "; expected ==, <, >, <= or >=");
  if (c.value == "mark")
    c.against = ExpectCommand::kMark;
  else if (c.value == "frame")
    c.against = ExpectCommand::kFrame;
  else if (Number(c.value, c.number))
    c.against = ExpectCommand::kNumber;
  else if (c.op == ExpectCommand::kEqual)
    c.against = ExpectCommand::kText;
  else
    Fail(where, "expected a number after " + c.op_text + ", got " + c.value);
  return c;
}

// The command of one line's words; throws InputError(where + what is wrong).
ScriptCommand Parse(const std::vector<std::string>& w, const std::string& where) {
  const std::string& cmd = w[0];
  const size_t n = w.size();
  if (cmd == "load") {
    Need(n >= 2, where, "load CASE [KEY=VALUE]...");
    return LoadCommand{w[1], std::vector<std::string>(w.begin() + 2, w.end())};
  }
  if (cmd == "click") {
    Need(n == 2, where, "click \"LABEL\"");
    return ClickCommand{w[1]};
  }
  if (cmd == "set") {
    Need(n == 3, where, "set \"LABEL\" VALUE");
    return SetCommand{w[1], w[2]};
  }
  if (cmd == "select") {
    Need(n == 3, where, "select \"LABEL\" \"ITEM\"");
    return SelectCommand{w[1], w[2]};
  }
  if (cmd == "mark") {
    Need(n == 1, where, "mark");
    return MarkCommand{};
  }
  if (cmd == "quit") {
    Need(n == 1, where, "quit");
    return QuitCommand{};
  }
  if (cmd == "drag") {
    Need(n == 3, where, "drag \"LABEL\" VALUE");
    DragCommand d{w[1], 0};
    if (!Number(w[2], d.value)) Fail(where, "expected a number to drag to, got " + w[2]);
    return d;
  }
  if (cmd == "wait") return ParseWait(w, where);
  if (cmd == "screenshot") {
    Need(n == 2 || n == 3, where, "screenshot FILE [WxH]");
    ScreenshotCommand c{w[1], 0, 0};
    if (n == 3 && !ParseScreenshotSize(w[2], c.width, c.height))
      Fail(where, "screenshot size: expected WxH, even, 16 to 8192, got " + w[2]);
    return c;
  }
  if (cmd == "record") {
    if (n == 3 && w[1] == "start") return RecordCommand{true, w[2]};
    if (n == 2 && w[1] == "stop") return RecordCommand{false, ""};
    Fail(where, "expected: record start FILE | record stop");
  }
  if (cmd == "expect") return ParseExpect(w, where);
  if (cmd == "show") {
    Need(n == 3 && w[1] == "panels" && (w[2] == "on" || w[2] == "off"), where,
         "show panels on|off");
    return ShowPanelsCommand{w[2] == "on"};
  }
  Fail(where, "unknown command '" + cmd + "'");
}

}  // namespace

bool ParseScreenshotSize(const std::string& text, int& width, int& height) {
  char tail = 0;
  return std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) == 2 && width >= 16 &&
         height >= 16 && width <= 8192 && height <= 8192 && width % 2 == 0 && height % 2 == 0;
}

std::vector<ScriptLine> ParseScript(std::istream& in, const std::string& file) {
  std::vector<ScriptLine> lines;
  std::string text;
  bool loaded = false;
  for (int n = 1; std::getline(in, text); ++n) {
    const std::string where = file + ":" + std::to_string(n) + ": ";
    const std::vector<std::string> words = Split(text, where);
    if (words.empty()) continue;
    ScriptCommand command = Parse(words, where);
    if (!loaded && !std::holds_alternative<LoadCommand>(command))
      throw InputError(where + "no case loaded yet: start the script with load CASE");
    loaded = true;
    lines.push_back({n, std::move(command)});
  }
  return lines;
}

}  // namespace droplab
