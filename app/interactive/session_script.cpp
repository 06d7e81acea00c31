#include "app/interactive/session_script.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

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

// The checks of one line; returns what is wrong, or "" when it is a valid command.
std::string Check(const std::vector<std::string>& w) {
  const std::string& cmd = w[0];
  const size_t n = w.size();
  const auto usage = [&](bool ok, const char* form) {
    return ok ? std::string() : std::string("expected: ") + form;
  };
  double v = 0;
  if (cmd == "load") return usage(n >= 2, "load CASE [KEY=VALUE]...");
  if (cmd == "click") return usage(n == 2, "click \"LABEL\"");
  if (cmd == "set") return usage(n == 3, "set \"LABEL\" VALUE");
  if (cmd == "select") return usage(n == 3, "select \"LABEL\" \"ITEM\"");
  if (cmd == "mark") return usage(n == 1, "mark");
  if (cmd == "quit") return usage(n == 1, "quit");
  if (cmd == "drag") {
    if (n != 3) return usage(false, "drag \"LABEL\" VALUE");
    return Number(w[2], v) ? "" : "expected a number to drag to, got " + w[2];
  }
  if (cmd == "wait") {
    const char* form = "wait t=SECONDS | wait frames=N | wait steady";
    if (n != 2) return usage(false, form);
    if (w[1] == "steady") return "";
    if (w[1].rfind("t=", 0) == 0)
      return Number(w[1].substr(2), v) && v >= 0
                 ? ""
                 : "wait t=: expected a time >= 0 in seconds, got " + w[1].substr(2);
    if (w[1].rfind("frames=", 0) == 0) {
      const std::string count = w[1].substr(7);
      char* end = nullptr;
      const long frames = std::strtol(count.c_str(), &end, 10);
      if (count.empty() || *end != '\0' || frames < 0 || frames > kMaxWaitFrames)
        return "wait frames=: expected a whole number from 0 to " + std::to_string(kMaxWaitFrames) +
               ", got " + count;
      return "";
    }
    return usage(false, form);
  }
  if (cmd == "screenshot") {
    if (n != 2 && n != 3) return usage(false, "screenshot FILE [WxH]");
    int width = 0, height = 0;
    if (n == 3 && !ParseScreenshotSize(w[2], width, height))
      return "screenshot size: expected WxH, even, 16 to 8192, got " + w[2];
    return "";
  }
  if (cmd == "record") {
    if ((n == 3 && w[1] == "start") || (n == 2 && w[1] == "stop")) return "";
    return usage(false, "record start FILE | record stop");
  }
  if (cmd == "expect") {
    if (n != 4) return usage(false, "expect \"LABEL\" == VALUE, or expect NAME OP VALUE");
    const std::string& op = w[2];
    if (op != "==" && op != "<" && op != ">" && op != "<=" && op != ">=")
      return "unknown comparison " + op + "; expected ==, <, >, <= or >=";
    if (op != "==" && w[3] != "mark" && w[3] != "frame" && !Number(w[3], v))
      return "expected a number after " + op + ", got " + w[3];
    return "";
  }
  if (cmd == "show") {
    return usage(n == 3 && w[1] == "panels" && (w[2] == "on" || w[2] == "off"),
                 "show panels on|off");
  }
  return "unknown command '" + cmd + "'";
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
    std::vector<std::string> words = Split(text, where);
    if (words.empty()) continue;
    if (const std::string problem = Check(words); !problem.empty())
      throw InputError(where + problem);
    if (!loaded && words[0] != "load")
      throw InputError(where + "no case loaded yet: start the script with load CASE");
    loaded = true;
    lines.push_back({n, std::move(words)});
  }
  return lines;
}

}  // namespace droplab
