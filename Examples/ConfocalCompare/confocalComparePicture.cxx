#include "confocalComparePicture.h"

#include "confocalProgramSupport.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace confocal
{

namespace
{
/// The value of component k of pixel (i, j) of a 2D image in [0, 1].
struct PixelReader
{
  vtkDataArray* Scalars = nullptr;
  int Dims[2] = { 0, 0 };
  double Scale = 1.0;

  explicit PixelReader(vtkImageData* image)
  {
    this->Scalars = image->GetPointData()->GetScalars();
    int dims[3];
    image->GetDimensions(dims);
    this->Dims[0] = dims[0];
    this->Dims[1] = dims[1];
    if (!this->Scalars || this->Scalars->GetNumberOfComponents() < 3)
    {
      throw RunError("internal error: a panel is not an RGB image");
    }
    this->Scale = this->Scalars->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0 : 1.0;
  }
  float Get(int i, int j, int k) const
  {
    const double v =
      this->Scalars->GetComponent(static_cast<vtkIdType>(j) * this->Dims[0] + i, k) * this->Scale;
    return static_cast<float>(std::min(std::max(v, 0.0), 1.0));
  }
};
} // namespace

Canvas::Canvas(int width, int height)
  : Width(width)
  , Height(height)
  , Pixels(static_cast<std::size_t>(width) * height * 3, 0.0f)
{
}

void Canvas::Paste(vtkImageData* image, int x, int y)
{
  const PixelReader in(image);
  for (int j = 0; j < in.Dims[1]; ++j)
  {
    for (int i = 0; i < in.Dims[0]; ++i)
    {
      const int u = x + i, v = y + j;
      if (u >= 0 && v >= 0 && u < this->Width && v < this->Height)
      {
        float* p = this->Pixel(u, v);
        for (int k = 0; k < 3; ++k)
        {
          p[k] = in.Get(i, j, k);
        }
      }
    }
  }
}

void Canvas::PasteFitted(vtkImageData* image, double aspect, int x, int y, int width, int height)
{
  const PixelReader in(image);
  // The fitted size: as large as the box allows with the physical aspect ratio.
  int w = width, h = static_cast<int>(std::lround(width / aspect));
  if (h > height)
  {
    h = height;
    w = std::max(1, static_cast<int>(std::lround(height * aspect)));
  }
  h = std::max(1, h);
  const int x0 = x + (width - w) / 2, y0 = y + (height - h) / 2;
  const double sx = static_cast<double>(in.Dims[0]) / w, sy = static_cast<double>(in.Dims[1]) / h;
  for (int v = 0; v < h; ++v)
  {
    // The source pixels under output pixel (u, v): [u sx, (u + 1) sx) x [v sy, (v + 1) sy).
    const int j0 = static_cast<int>(std::floor(v * sy));
    const int j1 =
      std::max(j0 + 1, std::min(in.Dims[1], static_cast<int>(std::ceil((v + 1) * sy))));
    for (int u = 0; u < w; ++u)
    {
      const int i0 = static_cast<int>(std::floor(u * sx));
      const int i1 =
        std::max(i0 + 1, std::min(in.Dims[0], static_cast<int>(std::ceil((u + 1) * sx))));
      float sum[3] = { 0.0f, 0.0f, 0.0f };
      for (int j = j0; j < j1; ++j)
      {
        for (int i = i0; i < i1; ++i)
        {
          for (int k = 0; k < 3; ++k)
          {
            sum[k] += in.Get(std::min(i, in.Dims[0] - 1), std::min(j, in.Dims[1] - 1), k);
          }
        }
      }
      const float n = static_cast<float>((j1 - j0) * (i1 - i0));
      const int px = x0 + u, py = y0 + v;
      if (px >= 0 && py >= 0 && px < this->Width && py < this->Height)
      {
        float* p = this->Pixel(px, py);
        for (int k = 0; k < 3; ++k)
        {
          p[k] = sum[k] / n;
        }
      }
    }
  }
}

namespace
{
vtkTextRenderer* TextRenderer()
{
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  if (!renderer)
  {
    throw RunError("VTK's text rendering is not available (RenderingFreeType)");
  }
  return renderer;
}

vtkSmartPointer<vtkTextProperty> LabelProperty(int fontSize)
{
  auto property = vtkSmartPointer<vtkTextProperty>::New();
  property->SetFontFamilyToArial();
  property->SetFontSize(fontSize);
  property->SetColor(1.0, 1.0, 1.0);
  property->SetJustificationToLeft();
  property->SetVerticalJustificationToBottom();
  return property;
}

// The width in pixels of `text` at 72 dpi, as RenderString draws it.
int TextWidth(const std::string& text, int fontSize)
{
  int box[4] = { 0, 0, 0, 0 };
  if (!TextRenderer()->GetBoundingBox(LabelProperty(fontSize), text, box, 72))
  {
    throw RunError("cannot measure the label '" + text + "'");
  }
  return box[1] - box[0] + 1;
}
} // namespace

int Canvas::DrawWrappedLabel(const std::string& text, int x, int top, int fontSize, int maxWidth)
{
  // The parts after each ", " (the separator stays with the part before it).
  std::vector<std::string> parts;
  for (std::size_t begin = 0; begin < text.size();)
  {
    const std::size_t comma = text.find(", ", begin);
    const std::size_t end = comma == std::string::npos ? text.size() : comma + 2;
    parts.push_back(text.substr(begin, end - begin));
    begin = end;
  }
  std::string line;
  for (const std::string& part : parts)
  {
    std::string longer = line + part;
    while (!longer.empty() && longer.back() == ' ')
    {
      longer.pop_back();
    }
    if (!line.empty() && TextWidth(longer, fontSize) > maxWidth)
    {
      while (!line.empty() && (line.back() == ' ' || line.back() == ','))
      {
        line.pop_back(); // the line ends where the list breaks
      }
      top = this->DrawLabel(line, x, top, fontSize);
      line = part;
    }
    else
    {
      line += part;
    }
  }
  return line.empty() ? top : this->DrawLabel(line, x, top, fontSize);
}

int Canvas::DrawLabel(const std::string& text, int x, int top, int fontSize)
{
  vtkTextRenderer* renderer = TextRenderer();
  vtkSmartPointer<vtkTextProperty> property = LabelProperty(fontSize);
  vtkNew<vtkImageData> rendered;
  int textDims[2] = { 0, 0 };
  if (!renderer->RenderString(property, text, rendered, textDims, 72))
  {
    throw RunError("cannot render the label '" + text + "'");
  }
  int extent[6];
  rendered->GetExtent(extent);
  // The image may be wider than the text (power-of-two sizes for textures): the band under
  // the text, which keeps it readable on bright panels, is as wide as the text (textDims).
  const int pad = 3;
  const int width = extent[1] - extent[0] + 1, height = extent[3] - extent[2] + 1;
  const int y0 = top - height - pad; // the text's bottom row on the canvas
  for (int v = std::max(0, y0 - pad); v < std::min(this->Height, top); ++v)
  {
    for (int u = std::max(0, x - pad); u < std::min(this->Width, x + textDims[0] + pad); ++u)
    {
      float* p = this->Pixel(u, v);
      for (int k = 0; k < 3; ++k)
      {
        p[k] *= 0.45f;
      }
    }
  }
  vtkDataArray* rgba = rendered->GetPointData()->GetScalars();
  const int components = rgba->GetNumberOfComponents();
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const int u = x + i, v = y0 + j;
      if (u < 0 || v < 0 || u >= this->Width || v >= this->Height)
      {
        continue;
      }
      const vtkIdType id = static_cast<vtkIdType>(j) * width + i;
      const double alpha = components == 4 ? rgba->GetComponent(id, 3) / 255.0 : 1.0;
      float* p = this->Pixel(u, v);
      for (int k = 0; k < 3; ++k)
      {
        const double value = rgba->GetComponent(id, std::min(k, components - 1)) / 255.0;
        p[k] = static_cast<float>(alpha * value + (1.0 - alpha) * static_cast<double>(p[k]));
      }
    }
  }
  return y0 - pad - 1;
}

vtkSmartPointer<vtkImageData> Canvas::ToImage() const
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(this->Width, this->Height, 1);
  vtkNew<vtkFloatArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(this->Width) * this->Height);
  std::copy(this->Pixels.begin(), this->Pixels.end(), rgb->GetPointer(0));
  image->GetPointData()->SetScalars(rgb);
  return image;
}

} // namespace confocal
