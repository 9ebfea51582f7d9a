#include "confocalCommandLine.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace confocal
{

CommandLine::CommandLine(std::string program, std::string synopsis, std::string description)
  : ProgramName(std::move(program))
  , Synopsis(std::move(synopsis))
  , Description(std::move(description))
{
}

void CommandLine::AddOption(const std::string& name, const std::string& alias,
  const std::string& metavar, const std::string& help, std::function<void(const std::string&)> set)
{
  Entry entry;
  entry.Name = name;
  entry.Alias = alias;
  entry.Metavar = metavar;
  entry.Help = help;
  entry.TakesValue = true;
  entry.Set = std::move(set);
  this->Entries.push_back(std::move(entry));
}

void CommandLine::AddFlag(const std::string& name, const std::string& alias,
  const std::string& help, std::function<void()> set)
{
  Entry entry;
  entry.Name = name;
  entry.Alias = alias;
  entry.Help = help;
  entry.Set = [set = std::move(set)](const std::string&) { set(); };
  this->Entries.push_back(std::move(entry));
}

void CommandLine::AddSection(const std::string& title)
{
  Entry entry;
  entry.Name = title;
  entry.IsSection = true;
  this->Entries.push_back(std::move(entry));
}

const CommandLine::Entry* CommandLine::Find(const std::string& name) const
{
  for (const Entry& entry : this->Entries)
  {
    if (!entry.IsSection && (entry.Name == name || (!entry.Alias.empty() && entry.Alias == name)))
    {
      return &entry;
    }
  }
  return nullptr;
}

std::vector<std::string> CommandLine::Parse(int argc, const char* const* argv) const
{
  std::vector<std::string> positional;
  bool optionsEnded = false;
  for (int i = 1; i < argc; ++i)
  {
    std::string argument = argv[i];
    if (optionsEnded || argument.size() < 2 || argument[0] != '-')
    {
      positional.push_back(argument);
      continue;
    }
    if (argument == "--")
    {
      optionsEnded = true;
      continue;
    }
    std::string value;
    bool hasInlineValue = false;
    const std::size_t equals = argument.find('=');
    if (argument.rfind("--", 0) == 0 && equals != std::string::npos)
    {
      value = argument.substr(equals + 1);
      argument = argument.substr(0, equals);
      hasInlineValue = true;
    }
    const Entry* entry = this->Find(argument);
    if (!entry)
    {
      throw UsageError("unknown option '" + argument + "' (see --help)");
    }
    if (entry->TakesValue)
    {
      if (!hasInlineValue)
      {
        if (i + 1 >= argc)
        {
          throw UsageError("option " + entry->Name + " needs a value " + entry->Metavar);
        }
        value = argv[++i];
      }
    }
    else if (hasInlineValue)
    {
      throw UsageError("option " + entry->Name + " takes no value");
    }
    entry->Set(value);
  }
  return positional;
}

std::string CommandLine::Help() const
{
  std::ostringstream text;
  text << "usage: " << this->ProgramName << " " << this->Synopsis << "\n\n"
       << this->Description << "\n";
  for (const Entry& entry : this->Entries)
  {
    if (entry.IsSection)
    {
      text << "\n" << entry.Name << ":\n";
      continue;
    }
    std::string head = "  " + entry.Name;
    if (!entry.Alias.empty())
    {
      head = "  " + entry.Alias + ", " + entry.Name;
    }
    if (entry.TakesValue)
    {
      head += " " + entry.Metavar;
    }
    // Help text starts in column 30, continuation lines are indented likewise.
    const std::string indent(30, ' ');
    text << head;
    if (head.size() + 2 > indent.size())
    {
      text << "\n" << indent;
    }
    else
    {
      text << std::string(indent.size() - head.size(), ' ');
    }
    for (char c : entry.Help)
    {
      text << c;
      if (c == '\n')
      {
        text << indent;
      }
    }
    text << "\n";
  }
  if (!this->Epilog.empty())
  {
    text << "\n" << this->Epilog << "\n";
  }
  return text.str();
}

double ParseNumber(const std::string& text, const std::string& what)
{
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
  {
    throw UsageError(what + ": '" + text + "' is not a finite number");
  }
  return value;
}

int ParseInteger(const std::string& text, const std::string& what)
{
  errno = 0;
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
    value < -2147483647L || value > 2147483647L)
  {
    throw UsageError(what + ": '" + text + "' is not an integer");
  }
  return static_cast<int>(value);
}

std::vector<std::string> SplitList(const std::string& text, char separator)
{
  std::vector<std::string> items;
  std::string item;
  std::istringstream stream(text);
  while (std::getline(stream, item, separator))
  {
    items.push_back(item);
  }
  if (!text.empty() && text.back() == separator)
  {
    items.emplace_back();
  }
  return items;
}

std::vector<double> ParseNumbers(
  const std::string& text, std::size_t count, const std::string& what)
{
  std::vector<double> values;
  for (const std::string& item : SplitList(text))
  {
    values.push_back(ParseNumber(item, what));
  }
  if ((count > 0 && values.size() != count) || values.empty())
  {
    throw UsageError(what + ": expected " + (count > 0 ? std::to_string(count) : "some") +
      " comma-separated numbers, got '" + text + "'");
  }
  return values;
}

int ParseChoice(
  const std::string& text, const std::vector<std::string>& choices, const std::string& what)
{
  for (std::size_t i = 0; i < choices.size(); ++i)
  {
    if (text == choices[i])
    {
      return static_cast<int>(i);
    }
  }
  std::string list;
  for (const std::string& choice : choices)
  {
    list += (list.empty() ? "" : "|") + choice;
  }
  throw UsageError(what + ": '" + text + "' is not one of " + list);
}

std::array<int, 2> ParseIntegerPair(const std::string& text, const std::string& what)
{
  const std::vector<std::string> items = SplitList(text);
  if (items.size() != 2)
  {
    throw UsageError(what + ": expected two comma-separated integers, got '" + text + "'");
  }
  return { ParseInteger(items[0], what), ParseInteger(items[1], what) };
}

std::array<double, 3> ParseVector3(const std::string& text, const std::string& what)
{
  const std::vector<double> x = ParseNumbers(text, 3, what);
  return { x[0], x[1], x[2] };
}

double ParseInRange(const std::string& text, const std::string& what, const std::string& symbol,
  double low, double high, bool open)
{
  const double x = ParseNumber(text, what);
  if (open ? !(x > low && x < high) : !(x >= low && x <= high))
  {
    std::ostringstream message;
    message << what << ": need " << low << (open ? " < " : " <= ") << symbol
            << (open ? " < " : " <= ") << high << ", got '" << text << "'";
    throw UsageError(message.str());
  }
  return x;
}

std::array<int, 2> ParseSize(const std::string& text, const std::string& what, int low, int high)
{
  const std::size_t x = text.find('x');
  if (x == std::string::npos)
  {
    throw UsageError(what + ": expected WxH such as 512x512, got '" + text + "'");
  }
  const int w = ParseInteger(text.substr(0, x), what);
  const int h = ParseInteger(text.substr(x + 1), what);
  if (w < low || h < low || w > high || h > high)
  {
    throw UsageError(what + ": width and height must be " + std::to_string(low) + ".." +
      std::to_string(high) + ", got '" + text + "'");
  }
  return { w, h };
}

std::array<double, 4> ParseLight(const std::string& text, const std::string& what)
{
  const std::vector<double> l = ParseNumbers(text, 0, what);
  if (l.size() != 3 && l.size() != 4)
  {
    throw UsageError(what + ": expected X,Y,Z or X,Y,Z,I, got '" + text + "'");
  }
  if (l[0] == 0 && l[1] == 0 && l[2] == 0)
  {
    throw UsageError(what + ": the direction must not be zero");
  }
  if (l.size() == 4 && !(l[3] >= 0))
  {
    throw UsageError(what + ": the intensity must be >= 0");
  }
  return { l[0], l[1], l[2], l.size() == 4 ? l[3] : 1.0 };
}

std::array<double, 5> ParsePhong(
  const std::string& text, const std::string& what, double maxShininess)
{
  const std::vector<double> p = ParseNumbers(text, 5, what);
  const auto unit = [](double x) { return x >= 0 && x <= 1; };
  if (!(p[0] >= 0 && unit(p[1]) && unit(p[2]) && unit(p[3]) && p[4] >= 0 && p[4] <= maxShininess))
  {
    std::ostringstream message;
    message << what << ": need Ia >= 0, a, d, s in [0, 1], h in [0, " << maxShininess << "]";
    throw UsageError(message.str());
  }
  return { p[0], p[1], p[2], p[3], p[4] };
}

std::string LowerCaseExtension(const std::string& fileName)
{
  const std::size_t dot = fileName.find_last_of('.');
  const std::size_t slash = fileName.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string extension = fileName.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

} // namespace confocal
