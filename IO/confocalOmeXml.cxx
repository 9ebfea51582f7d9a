#include "confocalOmeXml.h"

#include "confocalUtf8.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

namespace confocal::io
{
namespace
{

std::string LocalName(const std::string& qname)
{
  const auto colon = qname.find(':');
  return colon == std::string::npos ? qname : qname.substr(colon + 1);
}

std::string DecodeEntities(const std::string& s)
{
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    if (s[i] != '&')
    {
      out += s[i];
      continue;
    }
    const auto semi = s.find(';', i);
    if (semi == std::string::npos)
    {
      out += s[i];
      continue;
    }
    const std::string name = s.substr(i + 1, semi - i - 1);
    if (name == "amp")
      out += '&';
    else if (name == "lt")
      out += '<';
    else if (name == "gt")
      out += '>';
    else if (name == "quot")
      out += '"';
    else if (name == "apos")
      out += '\'';
    else if (name.size() > 1 && name[0] == '#')
    {
      const bool hex = name[1] == 'x' || name[1] == 'X';
      AppendUtf8(out,
        static_cast<std::uint32_t>(std::min(
          std::strtoul(name.c_str() + (hex ? 2 : 1), nullptr, hex ? 16 : 10), 0x110000UL)));
    }
    else
    {
      out += s.substr(i, semi - i + 1);
    }
    i = semi;
  }
  return out;
}

struct Element
{
  std::string Name;                              // local name
  std::map<std::string, std::string> Attributes; // local names
  bool End = false;
  bool SelfClosing = false;
};

// Reads the next start or end tag at or after `pos`; false at the end of the text.
bool NextElement(const std::string& xml, std::size_t& pos, Element& element, std::string& error)
{
  while (true)
  {
    const auto lt = xml.find('<', pos);
    if (lt == std::string::npos)
    {
      return false;
    }
    auto skipTo = [&](const char* terminator)
    {
      const auto e = xml.find(terminator, lt);
      pos = e == std::string::npos ? xml.size() : e + std::char_traits<char>::length(terminator);
    };
    if (xml.compare(lt, 4, "<!--") == 0)
    {
      skipTo("-->");
      continue;
    }
    if (xml.compare(lt, 9, "<![CDATA[") == 0)
    {
      skipTo("]]>");
      continue;
    }
    if (xml.compare(lt, 2, "<?") == 0)
    {
      skipTo("?>");
      continue;
    }
    if (xml.compare(lt, 2, "<!") == 0)
    {
      skipTo(">");
      continue;
    }
    element = Element();
    std::size_t i = lt + 1;
    if (i < xml.size() && xml[i] == '/')
    {
      element.End = true;
      ++i;
    }
    auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    const auto nameBegin = i;
    while (i < xml.size() && !isSpace(xml[i]) && xml[i] != '>' && xml[i] != '/')
    {
      ++i;
    }
    element.Name = LocalName(xml.substr(nameBegin, i - nameBegin));
    while (true)
    {
      while (i < xml.size() && isSpace(xml[i]))
      {
        ++i;
      }
      if (i >= xml.size())
      {
        error = "OME-XML ends inside the tag <" + element.Name + ">";
        return false;
      }
      if (xml[i] == '>')
      {
        pos = i + 1;
        return true;
      }
      if (xml[i] == '/' && i + 1 < xml.size() && xml[i + 1] == '>')
      {
        element.SelfClosing = true;
        pos = i + 2;
        return true;
      }
      const auto attrBegin = i;
      while (i < xml.size() && xml[i] != '=' && xml[i] != '>' && !isSpace(xml[i]))
      {
        ++i;
      }
      const std::string attr = LocalName(xml.substr(attrBegin, i - attrBegin));
      while (i < xml.size() && isSpace(xml[i]))
      {
        ++i;
      }
      if (i >= xml.size() || xml[i] != '=')
      {
        error = "OME-XML: malformed attribute '" + attr + "' in <" + element.Name + ">";
        return false;
      }
      ++i;
      while (i < xml.size() && isSpace(xml[i]))
      {
        ++i;
      }
      if (i >= xml.size() || (xml[i] != '"' && xml[i] != '\''))
      {
        error = "OME-XML: unquoted attribute '" + attr + "' in <" + element.Name + ">";
        return false;
      }
      const char quote = xml[i];
      const auto close = xml.find(quote, i + 1);
      if (close == std::string::npos)
      {
        error = "OME-XML ends inside an attribute of <" + element.Name + ">";
        return false;
      }
      element.Attributes[attr] = DecodeEntities(xml.substr(i + 1, close - i - 1));
      i = close + 1;
    }
  }
}

bool GetInt(const Element& e, const char* name, int& value, std::string& error)
{
  const auto it = e.Attributes.find(name);
  if (it == e.Attributes.end())
  {
    return false;
  }
  char* end = nullptr;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  if (end == it->second.c_str() || v < 0 || v > 100000000)
  {
    error = "OME-XML: " + e.Name + " " + name + "=\"" + it->second + "\" is not a valid count";
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

// Color: a signed 32-bit integer holding red, green, blue, alpha from the high byte down
// (OME's Color type; -16776961 is opaque red, 16711935 opaque green).
void GetColor(const Element& e, OmeChannel& channel)
{
  const auto it = e.Attributes.find("Color");
  if (it == e.Attributes.end())
  {
    return;
  }
  char* end = nullptr;
  const long long v = std::strtoll(it->second.c_str(), &end, 10);
  if (end == it->second.c_str() || *end != '\0' || v < -2147483648LL || v > 4294967295LL)
  {
    return; // not a colour: the channel has none
  }
  const auto rgba = static_cast<std::uint32_t>(v);
  for (int k = 0; k < 4; ++k)
  {
    channel.Color[k] = static_cast<std::uint8_t>(rgba >> (24 - 8 * k));
  }
  channel.HasColor = true;
}

void GetDouble(const Element& e, const char* name, double& value)
{
  const auto it = e.Attributes.find(name);
  if (it != e.Attributes.end())
  {
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (end != it->second.c_str() && std::isfinite(v) && v > 0.0)
    {
      value = v;
    }
  }
}

void GetString(const Element& e, const char* name, std::string& value)
{
  const auto it = e.Attributes.find(name);
  if (it != e.Attributes.end())
  {
    value = it->second;
  }
}

std::string BaseName(const std::string& path)
{
  const auto slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

} // namespace

std::string ParseOmeXml(const std::string& xml, OmeMetadata& ome)
{
  ome = OmeMetadata();
  std::size_t pos = 0;
  Element e;
  std::string error;
  std::vector<std::string> stack;
  // Depths (stack sizes after the start tag) of the first Image and its Pixels; 0 = not inside.
  std::size_t imageDepth = 0, pixelsDepth = 0;
  bool imageDone = false, havePixels = false;
  while (NextElement(xml, pos, e, error))
  {
    if (e.End)
    {
      if (!stack.empty())
      {
        if (stack.size() == pixelsDepth)
        {
          pixelsDepth = 0;
        }
        if (stack.size() == imageDepth)
        {
          imageDepth = 0;
          imageDone = true;
        }
        stack.pop_back();
      }
      continue;
    }
    if (stack.empty())
    {
      if (e.Name != "OME")
      {
        return std::string(); // some other XML: not ours to judge
      }
      ome.IsOme = true;
    }
    stack.push_back(e.Name);
    const std::size_t depth = stack.size();
    const std::string parent = depth >= 2 ? stack[depth - 2] : std::string();
    if (e.Name == "Image" && parent == "OME")
    {
      ++ome.NumberOfImages;
      if (!imageDone && imageDepth == 0)
      {
        imageDepth = depth;
        GetString(e, "Name", ome.ImageName);
      }
    }
    else if (e.Name == "Pixels" && imageDepth != 0 && depth == imageDepth + 1 && !havePixels)
    {
      havePixels = true;
      pixelsDepth = depth;
      OmePixels& p = ome.Pixels;
      GetInt(e, "SizeX", p.SizeX, error);
      GetInt(e, "SizeY", p.SizeY, error);
      GetInt(e, "SizeZ", p.SizeZ, error);
      GetInt(e, "SizeC", p.SizeC, error);
      GetInt(e, "SizeT", p.SizeT, error);
      GetString(e, "DimensionOrder", p.DimensionOrder);
      GetString(e, "Type", p.Type);
      GetDouble(e, "PhysicalSizeX", p.PhysicalSizeX);
      GetDouble(e, "PhysicalSizeY", p.PhysicalSizeY);
      GetDouble(e, "PhysicalSizeZ", p.PhysicalSizeZ);
      GetString(e, "PhysicalSizeXUnit", p.PhysicalSizeXUnit);
      GetString(e, "PhysicalSizeYUnit", p.PhysicalSizeYUnit);
      GetString(e, "PhysicalSizeZUnit", p.PhysicalSizeZUnit);
      GetDouble(e, "TimeIncrement", p.TimeIncrement);
      GetString(e, "TimeIncrementUnit", p.TimeIncrementUnit);
      if (!error.empty())
      {
        return error;
      }
    }
    else if (pixelsDepth != 0 && depth == pixelsDepth + 1 && e.Name == "Channel")
    {
      OmeChannel c;
      GetString(e, "Name", c.Name);
      GetInt(e, "SamplesPerPixel", c.SamplesPerPixel, error);
      GetColor(e, c);
      ome.Pixels.Channels.push_back(c);
    }
    else if (pixelsDepth != 0 && depth == pixelsDepth + 1 && e.Name == "TiffData")
    {
      OmeTiffData t;
      t.HasIFD = GetInt(e, "IFD", t.IFD, error);
      GetInt(e, "FirstC", t.FirstC, error);
      GetInt(e, "FirstZ", t.FirstZ, error);
      GetInt(e, "FirstT", t.FirstT, error);
      GetInt(e, "PlaneCount", t.PlaneCount, error);
      ome.Pixels.TiffData.push_back(t);
    }
    else if (pixelsDepth != 0 && depth == pixelsDepth + 2 && e.Name == "UUID" &&
      parent == "TiffData" && !ome.Pixels.TiffData.empty())
    {
      GetString(e, "FileName", ome.Pixels.TiffData.back().FileName);
    }
    if (!error.empty())
    {
      return error;
    }
    if (e.SelfClosing)
    {
      if (stack.size() == pixelsDepth)
      {
        pixelsDepth = 0;
      }
      if (stack.size() == imageDepth)
      {
        imageDepth = 0;
        imageDone = true;
      }
      stack.pop_back();
    }
  }
  if (!error.empty())
  {
    return error;
  }
  if (!ome.IsOme)
  {
    return std::string();
  }
  if (!havePixels)
  {
    return "OME-XML has no Image with a Pixels element";
  }
  const OmePixels& p = ome.Pixels;
  std::string order = p.DimensionOrder;
  std::string sorted = order;
  std::sort(sorted.begin(), sorted.end());
  if (order.size() != 5 || order.compare(0, 2, "XY") != 0 || sorted != "CTXYZ")
  {
    return "OME-XML: DimensionOrder \"" + order + "\" is not a permutation XY + {Z, C, T}";
  }
  if (p.SizeX < 1 || p.SizeY < 1 || p.SizeZ < 1 || p.SizeC < 1 || p.SizeT < 1)
  {
    std::ostringstream msg;
    msg << "OME-XML: invalid sizes SizeX=" << p.SizeX << " SizeY=" << p.SizeY
        << " SizeZ=" << p.SizeZ << " SizeC=" << p.SizeC << " SizeT=" << p.SizeT;
    return msg.str();
  }
  return std::string();
}

std::string MapOmePlanes(
  const OmePixels& pixels, int pageChannels, int pageCount, std::vector<int>& pageOfPlane)
{
  const int Z = pixels.SizeZ, T = pixels.SizeT, C = pageChannels;
  const long long planes = static_cast<long long>(C) * Z * T;
  std::ostringstream sizes;
  sizes << "SizeC=" << pixels.SizeC << ", SizeZ=" << Z << ", SizeT=" << T;
  if (C < 1 || planes > 100000000)
  {
    return "OME-XML: invalid sizes (" + sizes.str() + ")";
  }
  // Every plane is a page of its own: more planes than pages is an error, found before the
  // tables of planes are allocated (SizeZ=SizeT=10000 would take 800 MB).
  if (planes > pageCount)
  {
    std::ostringstream msg;
    msg << "OME-XML describes " << planes << " planes (" << sizes.str() << ") but the file has "
        << pageCount << (pageCount == 1 ? " page" : " pages");
    return msg.str();
  }

  // Strides of c, z, t in the plane order of DimensionOrder (its letters 3..5, fastest first).
  int stride[3] = { 0, 0, 0 }; // c, z, t
  int step = 1;
  for (int i = 2; i < 5; ++i)
  {
    const char axis = pixels.DimensionOrder[static_cast<std::size_t>(i)];
    const int index = axis == 'C' ? 0 : axis == 'Z' ? 1 : 2;
    stride[index] = step;
    step *= axis == 'C' ? C : axis == 'Z' ? Z : T;
  }
  // Plane number in DimensionOrder -> (c, z, t) -> our index c + C * (z + Z * t).
  std::vector<int> ourIndexOfPlane(static_cast<std::size_t>(planes));
  for (int t = 0; t < T; ++t)
  {
    for (int z = 0; z < Z; ++z)
    {
      for (int c = 0; c < C; ++c)
      {
        const int plane = c * stride[0] + z * stride[1] + t * stride[2];
        ourIndexOfPlane[static_cast<std::size_t>(plane)] = c + C * (z + Z * t);
      }
    }
  }

  pageOfPlane.assign(static_cast<std::size_t>(planes), -1);
  // TiffData without any attribute (or none at all) means "planes in order, one per IFD".
  const bool sequential = pixels.TiffData.empty() ||
    (pixels.TiffData.size() == 1 && !pixels.TiffData[0].HasIFD && pixels.TiffData[0].FirstC == 0 &&
      pixels.TiffData[0].FirstZ == 0 && pixels.TiffData[0].FirstT == 0 &&
      pixels.TiffData[0].FileName.empty() &&
      (pixels.TiffData[0].PlaneCount < 0 || pixels.TiffData[0].PlaneCount == planes));
  if (sequential)
  {
    if (pageCount != planes)
    {
      std::ostringstream msg;
      msg << "OME-XML describes " << planes << " planes (" << sizes.str() << ") but the file has "
          << pageCount << (pageCount == 1 ? " page" : " pages");
      return msg.str();
    }
    for (int p = 0; p < planes; ++p)
    {
      pageOfPlane[static_cast<std::size_t>(ourIndexOfPlane[static_cast<std::size_t>(p)])] = p;
    }
    return std::string();
  }

  // Planes named after one file are in this one, whatever its name now (files get renamed);
  // planes spread over several files are a multi-file data set.
  std::string other;
  for (const OmeTiffData& td : pixels.TiffData)
  {
    if (!td.FileName.empty())
    {
      if (other.empty())
      {
        other = BaseName(td.FileName);
      }
      else if (BaseName(td.FileName) != other)
      {
        return "OME-XML spreads the planes over several files (" + other + ", " +
          BaseName(td.FileName) + "): multi-file OME-TIFF is not supported";
      }
    }
  }
  for (const OmeTiffData& td : pixels.TiffData)
  {
    if (td.FirstC >= C || td.FirstZ >= Z || td.FirstT >= T)
    {
      std::ostringstream msg;
      msg << "OME-XML: TiffData FirstC=" << td.FirstC << " FirstZ=" << td.FirstZ
          << " FirstT=" << td.FirstT << " lies outside the stack (" << sizes.str() << ")";
      return msg.str();
    }
    const int first = td.FirstC * stride[0] + td.FirstZ * stride[1] + td.FirstT * stride[2];
    const int count = td.PlaneCount >= 0 ? td.PlaneCount : (td.HasIFD ? 1 : pageCount - td.IFD);
    for (int k = 0; k < count; ++k)
    {
      const long long plane = static_cast<long long>(first) + k;
      const long long page = static_cast<long long>(td.IFD) + k;
      if (plane >= planes)
      {
        return "OME-XML: TiffData maps more planes than the stack has (" + sizes.str() + ")";
      }
      if (page >= pageCount)
      {
        std::ostringstream msg;
        msg << "OME-XML puts a plane in IFD " << page << " but the file has " << pageCount
            << (pageCount == 1 ? " page" : " pages");
        return msg.str();
      }
      pageOfPlane[static_cast<std::size_t>(ourIndexOfPlane[static_cast<std::size_t>(plane)])] =
        static_cast<int>(page);
    }
  }
  for (std::size_t i = 0; i < pageOfPlane.size(); ++i)
  {
    if (pageOfPlane[i] < 0)
    {
      const int c = static_cast<int>(i) % C, z = (static_cast<int>(i) / C) % Z,
                t = static_cast<int>(i) / (C * Z);
      std::ostringstream msg;
      msg << "OME-XML maps no page to plane c=" << c << " z=" << z << " t=" << t << " ("
          << sizes.str() << ", " << pageCount << " pages)";
      return msg.str();
    }
  }
  return std::string();
}

} // namespace confocal::io
