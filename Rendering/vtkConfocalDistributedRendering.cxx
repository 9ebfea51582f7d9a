#include "vtkConfocalDistributedRendering.h"

#include "confocalPieceCompositing.h"

#include "vtkCommunicator.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <vector>

namespace cr = confocal::rendering;

vtkMultiProcessController* vtkConfocalDistributedRendering::ControllerFor(vtkInformation* outInfo)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  const int pieces = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES())
    : 1;
  const int piece =
    outInfo->Has(SDDP::UPDATE_PIECE_NUMBER()) ? outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (pieces > 1 && controller && controller->GetNumberOfProcesses() == pieces &&
    controller->GetLocalProcessId() == piece)
  {
    return controller;
  }
  return nullptr;
}

bool vtkConfocalDistributedRendering::AllOk(vtkMultiProcessController* controller, bool ok)
{
  int mine = ok ? 1 : 0, all = 0;
  controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  return all == 1;
}

void vtkConfocalDistributedRendering::Unite(
  vtkMultiProcessController* controller, int& channels, double ranges[])
{
  // One MAX reduction: the channel count, -low and high of each channel.
  double mine[1 + 2 * cr::MaxChannels], all[1 + 2 * cr::MaxChannels];
  mine[0] = channels;
  for (int c = 0; c < cr::MaxChannels; ++c)
  {
    const bool have = c < channels;
    mine[1 + 2 * c] = have ? -ranges[2 * c] : -1e300;
    mine[2 + 2 * c] = have ? ranges[2 * c + 1] : -1e300;
  }
  controller->AllReduce(mine, all, 1 + 2 * cr::MaxChannels, vtkCommunicator::MAX_OP);
  channels = static_cast<int>(all[0]);
  for (int c = 0; c < channels; ++c)
  {
    ranges[2 * c] = -all[1 + 2 * c];
    ranges[2 * c + 1] = all[2 + 2 * c];
  }
}

namespace
{
/// Where a picture's buffers are in a packet of floats: box, intensity, transmittance, RGB,
/// depth (every rank's packet has the same length).
struct PacketLayout
{
  std::size_t Intensity, Transmittance, ChannelRgb, Depth, Length;

  PacketLayout(int width, int height, int channels)
  {
    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    this->Intensity = 6;
    this->Transmittance = this->Intensity + pixels * channels;
    this->ChannelRgb = this->Transmittance + pixels * channels;
    this->Depth = this->ChannelRgb + 3 * pixels * channels;
    this->Length = this->Depth + pixels;
  }

  cr::PieceImage Piece(const float* packet) const
  {
    cr::PieceImage piece;
    std::copy(packet, packet + 6, piece.Box);
    piece.Intensity = packet + this->Intensity;
    piece.Transmittance = packet + this->Transmittance;
    piece.ChannelRgb = packet + this->ChannelRgb;
    piece.Depth = packet + this->Depth;
    return piece;
  }

  cr::RenderTarget Target(float* packet, int width, int height) const
  {
    cr::RenderTarget target;
    target.Width = width;
    target.Height = height;
    target.Intensity = packet + this->Intensity;
    target.Transmittance = packet + this->Transmittance;
    target.ChannelRgb = packet + this->ChannelRgb;
    target.Depth = packet + this->Depth;
    return target;
  }
};
} // namespace

void vtkConfocalDistributedRendering::Partial::Allocate(int width, int height, int channels)
{
  this->Width = width;
  this->Height = height;
  this->Channels = channels;
  const PacketLayout layout(width, height, channels);
  this->Packet.assign(layout.Length, 0.0f);
  std::fill(this->Packet.begin() + static_cast<std::ptrdiff_t>(layout.Transmittance),
    this->Packet.begin() + static_cast<std::ptrdiff_t>(layout.ChannelRgb), 1.0f);
  std::fill(this->Packet.begin() + static_cast<std::ptrdiff_t>(layout.Depth), this->Packet.end(),
    cr::NoDepth);
}

cr::RenderTarget vtkConfocalDistributedRendering::Partial::Target()
{
  return PacketLayout(this->Width, this->Height, this->Channels)
    .Target(this->Packet.data(), this->Width, this->Height);
}

namespace
{
/// Whether the ranks' boxes (6 per rank, in rank order) are z slabs of the same x and y extents
/// that follow each other in z: then the union of any run of neighbouring ranks is a box.
bool AreNeighbouringSlabs(const std::vector<double>& boxes, int ranks)
{
  for (int r = 0; r < ranks; ++r)
  {
    const double* b = &boxes[6 * static_cast<std::size_t>(r)];
    if (!(b[0] < b[1] && b[2] < b[3] && b[4] < b[5]))
    {
      return false; // (a rank without voxels)
    }
    const double* before = b - 6;
    if (r > 0 &&
      (b[0] != before[0] || b[1] != before[1] || b[2] != before[2] || b[3] != before[3] ||
        b[4] != before[5]))
    {
      return false;
    }
  }
  return true;
}

/**
 * The ranks' pictures composed in a tree: the group of ranks [lo, hi) is its halves' pictures
 * merged (MergePieces) by its first rank, which receives the second half's from its first rank;
 * the whole group's last step is ComposePieces on rank 0. No rank holds more than two
 * pictures (its own, merged in place, and the one it receives), where gathering them all on
 * rank 0 needs N + 1.
 */
class TreeComposition
{
public:
  TreeComposition(vtkMultiProcessController* controller, const cr::VolumeGeometry& whole,
    const cr::RayCamera& camera, const cr::RenderSettings& settings, const PacketLayout& layout,
    std::vector<float>& mine, std::vector<float>& other, const cr::RenderTarget& target)
    : Controller(controller)
    , Rank(controller->GetLocalProcessId())
    , Whole(whole)
    , Camera(camera)
    , Settings(settings)
    , Layout(layout)
    , Mine(mine)
    , Other(other)
    , Target(target)
  {
  }

  /// Composes the group [lo, hi); whether this rank leads it (holds its picture in Mine).
  bool Group(int lo, int hi)
  {
    if (hi - lo == 1)
    {
      return true;
    }
    const int mid = lo + (hi - lo + 1) / 2;
    const vtkIdType length = static_cast<vtkIdType>(this->Layout.Length);
    if (this->Rank >= mid)
    {
      if (this->Group(mid, hi))
      {
        this->Controller->Send(this->Mine.data(), length, lo, Tag);
      }
      return false;
    }
    if (!this->Group(lo, mid))
    {
      return false;
    }
    this->Other.resize(this->Layout.Length); // (only the ranks that merge)
    this->Controller->Receive(this->Other.data(), length, mid, Tag);
    const cr::PieceImage first = this->Layout.Piece(this->Mine.data());
    const cr::PieceImage second = this->Layout.Piece(this->Other.data());
    if (lo == 0 && hi == this->Controller->GetNumberOfProcesses())
    {
      cr::ComposePieces(this->Whole, this->Camera, this->Settings, { first, second }, this->Target);
      return true;
    }
    double box[6];
    cr::MergePieces(this->Whole, this->Camera, this->Settings, first, second,
      this->Layout.Target(this->Mine.data(), this->Camera.GetWidth(), this->Camera.GetHeight()),
      box); // (in place)
    std::copy(box, box + 6, this->Mine.begin());
    return true;
  }

private:
  static constexpr int Tag = 2612; ///< (a tag of its own among the controller's messages)
  vtkMultiProcessController* Controller;
  int Rank;
  const cr::VolumeGeometry& Whole;
  const cr::RayCamera& Camera;
  const cr::RenderSettings& Settings;
  const PacketLayout& Layout;
  std::vector<float>& Mine;  ///< this rank's packet (its picture, then its group's)
  std::vector<float>& Other; ///< the picture received
  cr::RenderTarget Target;
};
} // namespace

void vtkConfocalDistributedRendering::Compose(vtkMultiProcessController* controller,
  const cr::VolumeGeometry& whole, const cr::RayCamera& camera, const cr::RenderSettings& settings,
  Partial& partial, const cr::RenderTarget& target)
{
  const PacketLayout layout(partial.Width, partial.Height, partial.Channels);
  std::vector<float>& packet = partial.Packet;
  std::copy(partial.Box, partial.Box + 6, packet.begin());
  const int ranks = controller->GetNumberOfProcesses();
  const bool root = controller->GetLocalProcessId() == 0;
  // Z slabs (our sources' pieces) of more than two ranks compose in a tree; other cuts, and two
  // ranks, on rank 0 from all the pictures.
  std::vector<double> boxes(6 * static_cast<std::size_t>(ranks));
  controller->AllGather(partial.Box, boxes.data(), 6);
  if (ranks > 2 && AreNeighbouringSlabs(boxes, ranks))
  {
    TreeComposition tree(
      controller, whole, camera, settings, layout, packet, partial.Received, target);
    tree.Group(0, ranks);
    return;
  }
  std::vector<float>& all = partial.Received;
  all.resize(root ? layout.Length * static_cast<std::size_t>(ranks) : 0);
  controller->Gather(
    packet.data(), root ? all.data() : nullptr, static_cast<vtkIdType>(layout.Length), 0);
  if (!root)
  {
    return;
  }
  std::vector<cr::PieceImage> pieces;
  for (int r = 0; r < ranks; ++r)
  {
    pieces.push_back(layout.Piece(all.data() + layout.Length * static_cast<std::size_t>(r)));
  }
  cr::ComposePieces(whole, camera, settings, pieces, target);
}
