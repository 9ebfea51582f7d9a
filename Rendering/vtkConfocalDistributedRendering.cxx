#include "vtkConfocalDistributedRendering.h"

#include "confocalPieceCompositing.h"

#include "vtkCommunicator.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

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

void vtkConfocalDistributedRendering::Partial::Allocate(int width, int height, int channels)
{
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  // An empty piece: no light, fully transparent, no depth.
  this->Intensity.assign(pixels * channels, 0.0f);
  this->Transmittance.assign(pixels * channels, 1.0f);
  this->ChannelRgb.assign(pixels * channels * 3, 0.0f);
  this->Depth.assign(pixels, cr::NoDepth);
}

void vtkConfocalDistributedRendering::Compose(vtkMultiProcessController* controller,
  const cr::VolumeGeometry& whole, const cr::RayCamera& camera, const cr::RenderSettings& settings,
  const Partial& partial, const cr::RenderTarget& target)
{
  // One packet per rank, all of the same length: box, intensity, transmittance, RGB, depth.
  std::vector<float> packet(6);
  std::copy(partial.Box, partial.Box + 6, packet.begin());
  for (const std::vector<float>* part :
    { &partial.Intensity, &partial.Transmittance, &partial.ChannelRgb, &partial.Depth })
  {
    packet.insert(packet.end(), part->begin(), part->end());
  }
  const int ranks = controller->GetNumberOfProcesses();
  const bool root = controller->GetLocalProcessId() == 0;
  std::vector<float> all(root ? packet.size() * static_cast<std::size_t>(ranks) : 0);
  controller->Gather(
    packet.data(), root ? all.data() : nullptr, static_cast<vtkIdType>(packet.size()), 0);
  if (!root)
  {
    return;
  }
  std::vector<cr::PieceImage> pieces(static_cast<std::size_t>(ranks));
  for (int r = 0; r < ranks; ++r)
  {
    const float* p = all.data() + packet.size() * static_cast<std::size_t>(r);
    cr::PieceImage& piece = pieces[static_cast<std::size_t>(r)];
    std::copy(p, p + 6, piece.Box);
    p += 6;
    piece.Intensity = p;
    p += partial.Intensity.size();
    piece.Transmittance = p;
    p += partial.Transmittance.size();
    piece.ChannelRgb = p;
    p += partial.ChannelRgb.size();
    piece.Depth = p;
  }
  cr::ComposePieces(whole, camera, settings, pieces, target);
}
