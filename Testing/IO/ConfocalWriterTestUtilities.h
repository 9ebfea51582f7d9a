// Helpers of the writer tests: synthetic stacks, writing, comparing, temporary files.
#ifndef ConfocalWriterTestUtilities_h
#define ConfocalWriterTestUtilities_h

#include "ConfocalIOTestUtilities.h"

#include "vtkConfocalStackMetadata.h"
#include "vtkConfocalStackWriter.h"

#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <dirent.h>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace confocal_test
{

inline std::string Temp(const std::string& name)
{
  return std::string(CONFOCAL_TEST_TEMP_DIR) + "/" + name;
}

inline bool Exists(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0;
}

// Every entry of `dir` whose name starts with `prefix`.
inline std::vector<std::string> Entries(const std::string& dir, const std::string& prefix)
{
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str()))
  {
    while (dirent* e = ::readdir(d))
    {
      const std::string name = e->d_name;
      if (name.rfind(prefix, 0) == 0)
      {
        names.push_back(name);
      }
    }
    ::closedir(d);
  }
  return names;
}

// A stack with distinct, deterministic voxels: value(i, j, k, c) = some hash, in range for type.
inline vtkSmartPointer<vtkImageData> MakeStack(int type, int nx, int ny, int nz, int channels,
  const double spacing[3], const char* unit, int significantBits = 0)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  vtkSmartPointer<vtkDataArray> a;
  a.TakeReference(vtkDataArray::CreateDataArray(type));
  a->SetName(vtkConfocalStackMetadata::IntensityArrayName);
  a->SetNumberOfComponents(channels);
  a->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny * nz);
  for (vtkIdType id = 0; id < a->GetNumberOfTuples(); ++id)
  {
    for (int c = 0; c < channels; ++c)
    {
      const unsigned h =
        static_cast<unsigned>(id * 2654435761u + static_cast<unsigned>(c) * 40503u);
      double v = 0;
      if (type == VTK_UNSIGNED_CHAR)
        v = h % 256;
      else if (type == VTK_UNSIGNED_SHORT)
        v = h % (significantBits ? (1u << significantBits) : 65536u);
      else
        v = static_cast<double>(h % 100000) / 7.0 - 5000.0;
      a->SetComponent(id, c, v);
    }
  }
  image->GetPointData()->SetScalars(a);
  vtkConfocalStackMetadata md;
  for (int c = 0; c < channels; ++c)
  {
    md.ChannelNames.push_back("ch" + std::to_string(c));
  }
  md.SpacingUnit = unit;
  md.SignificantBits = significantBits;
  md.WriteTo(image, a);
  return image;
}

inline int Write(vtkImageData* image, const std::string& file, std::string* error = nullptr)
{
  vtkNew<vtkConfocalStackWriter> writer;
  MessageCatcher messages(writer);
  writer->SetInputData(image);
  writer->SetFileName(file.c_str());
  const int ok = writer->Write();
  EXPECT_EQ(ok == 1, writer->GetErrorCode() == vtkErrorCode::NoError);
  if (error)
  {
    *error = messages.LastError();
  }
  return ok;
}

inline void ExpectSameVoxels(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetScalars();
  ASSERT_NE(y, nullptr);
  ASSERT_EQ(x->GetDataType(), y->GetDataType());
  ASSERT_EQ(x->GetNumberOfComponents(), y->GetNumberOfComponents());
  ASSERT_EQ(x->GetNumberOfTuples(), y->GetNumberOfTuples());
  const auto bytes = static_cast<std::size_t>(x->GetNumberOfValues()) * x->GetDataTypeSize();
  EXPECT_EQ(0, std::memcmp(x->GetVoidPointer(0), y->GetVoidPointer(0), bytes));
}

// "key value" lines printed by a python snippet, as a map.
inline std::map<std::string, std::string> Lines(const std::string& text)
{
  std::map<std::string, std::string> m;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    const auto space = line.find(' ');
    if (space != std::string::npos)
    {
      m[line.substr(0, space)] = line.substr(space + 1);
    }
  }
  return m;
}

} // namespace confocal_test

#endif
