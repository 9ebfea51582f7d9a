/**
 * @file confocalProgramSupport.h
 * @brief What the example programs share around a VTK pipeline: one-line error messages from
 * vtkErrorMacro, Ctrl-C that stops the work cleanly, a terminal progress bar, JSON output, and
 * picture files written atomically with OpenImageIO.
 */
#ifndef confocalProgramSupport_h
#define confocalProgramSupport_h

#include "confocalCommandLine.h" // for LowerCaseExtension

#include "vtkCommand.h"
#include "vtkSmartPointer.h"

#include <stdexcept>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkImageData;

namespace confocal
{

/// A failure the program reports in one line and exits with status 1.
struct RunError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// The work was stopped by SIGINT (Ctrl-C) or SIGTERM; programs exit with 128 + Signal.
struct Interrupted : std::runtime_error
{
  explicit Interrupted(int signal);
  int Signal;
};

/**
 * SIGINT and SIGTERM stop the work instead of killing the process, so that no output is left
 * half-written. Install() sets the handlers; the first signal makes Requested() true and, from
 * a watcher thread, sets AbortExecute on every algorithm being watched, again every 2 ms (the
 * pipeline clears it when an algorithm starts), so that the running one returns within its
 * abort check; the program then throws Interrupted at its next Check() and removes what it had
 * not finished. A second signal of the same kind kills the process at once (the default action).
 */
class Interruption
{
public:
  static void Install();
  static bool Requested();
  /// Throws Interrupted if a signal came.
  static void Check();
  /// Aborts `algorithm` when a signal comes, until Forget() (which the program must call before
  /// the algorithm is deleted; Watch keeps a reference meanwhile).
  static void Watch(vtkAlgorithm* algorithm);
  static void Forget(vtkAlgorithm* algorithm);
  /// Forgets every algorithm (before the program returns from main).
  static void ForgetAll();
};

/// Interruption::Watch for the lifetime of a scope (declare it after the algorithm).
class AbortOnInterrupt
{
public:
  explicit AbortOnInterrupt(vtkAlgorithm* algorithm)
    : Algorithm(algorithm)
  {
    Interruption::Watch(algorithm);
  }
  ~AbortOnInterrupt() { Interruption::Forget(this->Algorithm); }
  AbortOnInterrupt(const AbortOnInterrupt&) = delete;
  AbortOnInterrupt& operator=(const AbortOnInterrupt&) = delete;

private:
  vtkAlgorithm* Algorithm;
};

/**
 * Collects the errors of the algorithms it watches instead of letting VTK print them. The
 * message of vtkErrorMacro ("ERROR: In file, line n\nvtkClass (0x...): text") is reduced to its
 * text. Check() throws Interrupted if a signal came (the errors of an aborted pipeline are only
 * its consequence), else RunError with the first error. Warnings are printed at once, one line
 * each, after `WarningPrefix` ("confocal-render: warning: ").
 */
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Watch(vtkAlgorithm* algorithm);
  void Execute(vtkObject* caller, unsigned long event, void* callData) override;
  /// Throws Interrupted or RunError (see above); `context` prefixes the message if given.
  void Check(const std::string& context = std::string()) const;
  const std::vector<std::string>& GetMessages() const { return this->Messages; }
  void SetWarningPrefix(const std::string& prefix) { this->WarningPrefix = prefix; }

private:
  std::vector<std::string> Messages;
  std::string WarningPrefix = "warning: ";
};

/// Draws "label [=====>    ]  45%" on standard error while algorithms progress, when standard
/// error is a terminal and the bar is enabled.
class ProgressBar : public vtkCommand
{
public:
  static ProgressBar* New() { return new ProgressBar; }
  void Watch(vtkAlgorithm* algorithm, const std::string& label);
  void Execute(vtkObject* caller, unsigned long event, void* callData) override;
  void SetEnabled(bool enabled) { this->Enabled = enabled; }
  /// Draws the bar for `fraction` of the work with `label`, e.g. for a sequence of frames.
  void Show(const std::string& label, double fraction);
  /// Ends the current line if a bar was drawn.
  void Finish();

private:
  bool Enabled = true;
  bool Drawn = false;
  int LastPercent = -1;
  std::vector<std::pair<vtkAlgorithm*, std::string>> Labels;
};

/// Builds a JSON text by hand: objects, arrays, numbers, strings (escaped).
class Json
{
public:
  static std::string String(const std::string& text);
  static std::string Number(double value);
  static std::string Array(const std::vector<std::string>& items);
  /// `members` are (key, already-encoded value) pairs, printed in order.
  static std::string Object(
    const std::vector<std::pair<std::string, std::string>>& members, int indent = 0);
};

/**
 * Writes the "RGB" float picture (3 components in [0, 1], VTK rows bottom-up) as an 8-bit PNG
 * or a 16-bit TIFF (chosen by the file's extension), top row first. The file appears whole or
 * not at all: it is written under a temporary name and renamed.
 */
void WritePicture(vtkImageData* rgb, const std::string& fileName);
/**
 * Writes "RGB" float pictures (as for WritePicture) as the frames of one animated GIF that
 * loops forever, `framesPerSecond` frames a second; atomically, like WritePicture.
 */
void WriteAnimatedGif(const std::vector<vtkSmartPointer<vtkImageData>>& frames,
  const std::string& fileName, double framesPerSecond);
/// Writes the point scalars of a 2D image unchanged as a 32-bit float TIFF, one channel per
/// component, top row first, atomically.
void WriteFloatTiff(vtkImageData* image, const std::string& fileName);

} // namespace confocal

#endif
