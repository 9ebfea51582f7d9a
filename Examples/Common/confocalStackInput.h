/**
 * @file confocalStackInput.h
 * @brief Which stack the example programs read: files (one multi-page TIFF, a printf pattern
 * with a range of numbers, or a list of single-page files) or the built-in phantom; the options
 * that choose it, and the pipeline source they make.
 */
#ifndef confocalStackInput_h
#define confocalStackInput_h

#include "vtkSmartPointer.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

class vtkAlgorithm;

namespace confocal
{

class CommandLine;

struct StackInputOptions
{
  std::vector<std::string> Inputs; // the positional arguments; none: the phantom
  std::optional<std::array<int, 2>> FileRange;
  std::string Phantom = "paramecium-18";
  int Seed = 1;
  bool Clean = false;
  std::optional<std::array<double, 3>> Spacing; // overrides the file's, micrometres
  int Frame = 0;                                // the time point of a time series
};

/// --phantom (its help names `input.Phantom` as the default), --seed, --clean, --files,
/// --spacing and --frame.
void AddStackInputOptions(CommandLine& cli, StackInputOptions& input);
/// What can be checked once the command line is parsed (the positional arguments set): --files
/// needs exactly one INPUT, a pattern that expands over the range. Throws UsageError.
void CheckStackInputOptions(const StackInputOptions& input);
/// The vtkConfocalStackReader for the INPUT arguments, or the vtkConfocalPhantomSource when
/// there are none. An unknown phantom is a UsageError; the files are read only on update.
vtkSmartPointer<vtkAlgorithm> MakeStackSource(const StackInputOptions& input);
/// How the input is named in messages and JSON: "phantom:NAME[:clean]", the file, or the first
/// file and how many more.
std::string StackInputName(const StackInputOptions& input);

} // namespace confocal

#endif
