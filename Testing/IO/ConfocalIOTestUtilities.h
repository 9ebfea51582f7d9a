// Helpers of the IO tests: the oracles written by Testing/Fixtures/write_fixtures.py
// (NAME.raw + NAME.expect), error capture, voxel comparison.
#ifndef ConfocalIOTestUtilities_h
#define ConfocalIOTestUtilities_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace confocal_test
{

inline std::string Fixture(const std::string& name)
{
  return std::string(CONFOCAL_FIXTURES_DIR) + "/" + name;
}

inline std::string Data(const std::string& name)
{
  return std::string(CONFOCAL_TEST_DATA_DIR) + "/" + name;
}

/// What write_fixtures.py says a file must read as: voxels with axes (T, Z, C, Y, X), Y in the
/// file's row order (row 0 at the top).
struct Expected
{
  std::string DType;
  int T = 0, Z = 0, C = 0, Y = 0, X = 0;
  double Spacing[3] = { 0, 0, 0 };
  std::string Unit;
  int Bits = -1;
  std::string Kind;
  std::vector<std::string> Channels;
  /// One per channel: RGB in [0, 1], or NaN where the file gives none.
  std::vector<std::array<double, 3>> Colors;
  double Interval = 0.0; ///< seconds between time points, 0 when unknown
  std::vector<char> Raw;

  std::size_t ItemSize() const
  {
    if (DType == "uint8" || DType == "int8")
      return 1;
    if (DType == "uint16" || DType == "int16")
      return 2;
    if (DType == "float64")
      return 8;
    return 4;
  }

  /// The oracle's value of (t, z, c, y, x) as a double (all types here convert exactly).
  double Value(int t, int z, int c, int y, int x) const
  {
    const std::size_t index = (((static_cast<std::size_t>(t) * Z + z) * C + c) * Y + y) * X + x;
    const char* p = Raw.data() + index * ItemSize();
    if (DType == "uint8")
      return static_cast<double>(*reinterpret_cast<const std::uint8_t*>(p));
    if (DType == "int8")
      return static_cast<double>(*reinterpret_cast<const std::int8_t*>(p));
    if (DType == "uint16")
      return static_cast<double>(*reinterpret_cast<const std::uint16_t*>(p));
    if (DType == "int16")
      return static_cast<double>(*reinterpret_cast<const std::int16_t*>(p));
    if (DType == "uint32")
      return static_cast<double>(*reinterpret_cast<const std::uint32_t*>(p));
    if (DType == "int32")
      return static_cast<double>(*reinterpret_cast<const std::int32_t*>(p));
    if (DType == "float32")
      return static_cast<double>(*reinterpret_cast<const float*>(p));
    return *reinterpret_cast<const double*>(p);
  }
};

/// Loads Fixture(base + ".expect") and its .raw; false (with a gtest failure) if missing.
inline bool LoadExpected(const std::string& base, Expected& e)
{
  std::ifstream text(Fixture(base + ".expect"));
  if (!text)
  {
    ADD_FAILURE() << "missing oracle " << Fixture(base + ".expect");
    return false;
  }
  std::string line;
  while (std::getline(text, line))
  {
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "dtype")
      in >> e.DType;
    else if (key == "shape")
      in >> e.T >> e.Z >> e.C >> e.Y >> e.X;
    else if (key == "spacing")
      in >> e.Spacing[0] >> e.Spacing[1] >> e.Spacing[2];
    else if (key == "unit")
      in >> e.Unit;
    else if (key == "bits")
      in >> e.Bits;
    else if (key == "kind")
      e.Kind = line.substr(5);
    else if (key == "channel")
      e.Channels.push_back(line.substr(8));
    else if (key == "color")
    {
      std::array<double, 3> rgb;
      std::string first;
      in >> first;
      if (first == "none")
      {
        rgb.fill(std::nan(""));
      }
      else
      {
        rgb[0] = std::stod(first);
        in >> rgb[1] >> rgb[2];
      }
      e.Colors.push_back(rgb);
    }
    else if (key == "interval")
      in >> e.Interval;
  }
  if (e.Colors.empty())
  {
    e.Colors.assign(e.Channels.size(), { std::nan(""), std::nan(""), std::nan("") });
  }
  std::ifstream raw(Fixture(base + ".raw"), std::ios::binary | std::ios::ate);
  e.Raw.resize(raw ? static_cast<std::size_t>(raw.tellg()) : 0);
  raw.seekg(0);
  raw.read(e.Raw.data(), static_cast<std::streamsize>(e.Raw.size()));
  const std::size_t expected = static_cast<std::size_t>(e.T) * e.Z * e.C * e.Y * e.X * e.ItemSize();
  if (e.Raw.size() != expected)
  {
    ADD_FAILURE() << base << ".raw has " << e.Raw.size() << " bytes, expected " << expected;
    return false;
  }
  return true;
}

/// Compares the voxels of `image` (whatever extent it has) with the oracle at time `t`.
/// `channel` -1: every component c is the oracle's channel c; else the single component is
/// oracle channel `channel`. `flipped`: VTK row j is the file's row Y - 1 - j (the default).
/// Returns the number of voxels compared; reports the first few differences.
inline std::size_t CompareVoxels(
  vtkImageData* image, const Expected& e, int t, int channel = -1, bool flipped = true)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  if (!a)
  {
    ADD_FAILURE() << "no scalars";
    return 0;
  }
  int ext[6];
  image->GetExtent(ext);
  const int nc = a->GetNumberOfComponents();
  std::size_t compared = 0, mismatches = 0;
  for (int k = ext[4]; k <= ext[5]; ++k)
    for (int j = ext[2]; j <= ext[3]; ++j)
      for (int i = ext[0]; i <= ext[1]; ++i)
      {
        const vtkIdType id =
          (static_cast<vtkIdType>(k - ext[4]) * (ext[3] - ext[2] + 1) + (j - ext[2])) *
            (ext[1] - ext[0] + 1) +
          (i - ext[0]);
        for (int c = 0; c < nc; ++c)
        {
          const int oc = channel >= 0 ? channel : c;
          const double want = e.Value(t, k, oc, flipped ? e.Y - 1 - j : j, i);
          const double got = a->GetComponent(id, c);
          ++compared;
          if (!(want == got || (want != want && got != got)))
          {
            if (++mismatches <= 5)
            {
              ADD_FAILURE() << "voxel (" << i << ", " << j << ", " << k << ") component " << c
                            << ": read " << got << ", tifffile says " << want;
            }
          }
        }
      }
  EXPECT_EQ(mismatches, 0u);
  return compared;
}

/// Collects the text of ErrorEvent and WarningEvent of one object.
class MessageCatcher
{
public:
  explicit MessageCatcher(vtkObject* object)
  {
    vtkNew<vtkCallbackCommand> cb;
    this->Command = vtkSmartPointer<vtkCommand>(cb);
    cb->SetClientData(this);
    cb->SetCallback(
      [](vtkObject*, unsigned long event, void* self, void* callData)
      {
        auto* me = static_cast<MessageCatcher*>(self);
        const std::string text = callData ? static_cast<const char*>(callData) : "";
        (event == vtkCommand::ErrorEvent ? me->Errors : me->Warnings).push_back(text);
      });
    this->Object = object;
    this->Tags[0] = object->AddObserver(vtkCommand::ErrorEvent, cb);
    this->Tags[1] = object->AddObserver(vtkCommand::WarningEvent, cb);
  }
  ~MessageCatcher()
  {
    this->Object->RemoveObserver(this->Tags[0]);
    this->Object->RemoveObserver(this->Tags[1]);
  }
  MessageCatcher(const MessageCatcher&) = delete;
  MessageCatcher& operator=(const MessageCatcher&) = delete;

  /// The message of the last error without VTK's "ERROR: In file, line" header and the
  /// "vtkClass (0x...): " prefix.
  std::string LastError() const { return this->Errors.empty() ? "" : Strip(this->Errors.back()); }

  static std::string Strip(std::string text)
  {
    const auto prefix = text.find("): ");
    if (prefix != std::string::npos)
    {
      text = text.substr(prefix + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    return text;
  }

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

private:
  vtkSmartPointer<vtkCommand> Command;
  vtkObject* Object = nullptr;
  unsigned long Tags[2] = { 0, 0 };
};

/// Runs a command line and returns its standard output (and its exit status in `status`).
inline std::string RunCommand(const std::string& command, int& status)
{
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe)
  {
    status = -1;
    return output;
  }
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
  {
    output.append(buffer, n);
  }
  status = ::pclose(pipe);
  return output;
}

} // namespace confocal_test

#endif
