/**
 * @file confocalCommandLine.h
 * @brief A small command-line parser for the example programs: options with values, flags,
 * positional arguments, generated --help, and parsers for the values they take.
 *
 * Usage errors throw confocal::UsageError (programs exit with status 2); options are matched
 * exactly ("--mode mip" or "--mode=mip"), short aliases like "-o" are allowed.
 */
#ifndef confocalCommandLine_h
#define confocalCommandLine_h

#include <array>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace confocal
{

/// A mistake in the command line (unknown option, missing or malformed value).
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

class CommandLine
{
public:
  CommandLine(std::string program, std::string synopsis, std::string description);

  /// An option that takes a value: `--name VALUE` or `--name=VALUE`; `alias` may be "-o".
  /// `set` receives the text and may throw UsageError.
  void AddOption(const std::string& name, const std::string& alias, const std::string& metavar,
    const std::string& help, std::function<void(const std::string&)> set);
  /// A flag without a value.
  void AddFlag(const std::string& name, const std::string& alias, const std::string& help,
    std::function<void()> set);
  /// A heading in --help between groups of options.
  void AddSection(const std::string& title);
  /// Free text printed at the end of --help (examples, conventions).
  void SetEpilog(const std::string& text) { this->Epilog = text; }

  /// Parses argv; returns the positional arguments. Throws UsageError.
  std::vector<std::string> Parse(int argc, const char* const* argv) const;
  std::string Help() const;
  const std::string& Program() const { return this->ProgramName; }

private:
  struct Entry
  {
    std::string Name, Alias, Metavar, Help;
    bool TakesValue = false;
    bool IsSection = false;
    std::function<void(const std::string&)> Set;
  };
  const Entry* Find(const std::string& name) const;

  std::string ProgramName, Synopsis, Description, Epilog;
  std::vector<Entry> Entries;
};

/// Value parsers: each throws UsageError naming `what` when the text is not valid.
double ParseNumber(const std::string& text, const std::string& what);
int ParseInteger(const std::string& text, const std::string& what);
/// Comma-separated numbers: exactly `count` of them (count > 0) or any number (count = 0).
std::vector<double> ParseNumbers(
  const std::string& text, std::size_t count, const std::string& what);
std::vector<std::string> SplitList(const std::string& text, char separator = ',');
/// The file name's extension in lower case, without the dot ("png", "tif"); "" if none.
std::string LowerCaseExtension(const std::string& fileName);
/// Two comma-separated integers, "FIRST,LAST".
std::array<int, 2> ParseIntegerPair(const std::string& text, const std::string& what);
/// Three comma-separated numbers, "X,Y,Z".
std::array<double, 3> ParseVector3(const std::string& text, const std::string& what);
/// A number within [low, high], or within (low, high) when `open`; the error names it `symbol`
/// ("need 0 < DEG < 180").
double ParseInRange(const std::string& text, const std::string& what, const std::string& symbol,
  double low, double high, bool open = false);
/// "WxH" (a picture or window size) with each side within [low, high].
std::array<int, 2> ParseSize(const std::string& text, const std::string& what, int low, int high);
/// A directional light "X,Y,Z[,I]": the direction towards it (not zero), intensity I >= 0
/// (default 1).
std::array<double, 4> ParseLight(const std::string& text, const std::string& what);
/// Phong's terms "Ia,a,d,s,h": Ia >= 0, a, d, s in [0, 1], h in [0, maxShininess].
std::array<double, 5> ParsePhong(
  const std::string& text, const std::string& what, double maxShininess);
/// `text` must be one of `choices`; returns its index.
int ParseChoice(
  const std::string& text, const std::vector<std::string>& choices, const std::string& what);

} // namespace confocal

#endif
