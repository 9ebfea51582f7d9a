/**
 * @class vtkConfocalPhantomSource
 * @brief Synthetic confocal z-stack: cells with nucleus, micronucleus, vacuoles, membrane and
 * filaments, blurred by an anisotropic Gaussian PSF, with Poisson and Gaussian noise.
 *
 * A source (no input, one vtkImageData output) in the stack layout of
 * vtkConfocalStackMetadata: point scalars "Intensity" with one component per channel (named
 * after the channels), spacing in micrometres ("SpacingUnit" = "um"), "SignificantBits" 8 or
 * 16 (0 for float). It is the default input of the tools and the ground truth of quality
 * measurements: with Noise off it produces the clean volume of the same geometry, blur, offset
 * and scaling; the geometry is queryable (cells, signed distance to the cell boundary, unblurred
 * clean intensity at a point).
 *
 * Units: lengths in micrometres (um), intensities in counts of the output type. The model, the
 * SNR definition and the presets are in confocalPhantomModel.h and docs/phantom.md. In short:
 * clean = Background + Signal * (density (*) Gaussian PSF), noisy = Background + Gain *
 * Poisson((clean - Background) / Gain) + ReadNoise * Normal(0, 1), where Gain makes the
 * noise standard deviation at density 1 equal to Signal / SNR.
 *
 * Presets (SetPreset) set every parameter; parameters can be changed afterwards. The
 * constructor applies "paramecium-18". Output is deterministic for a given Seed, for any number
 * of threads and for any requested sub-extent (the source can produce sub-extents).
 */
#ifndef vtkConfocalPhantomSource_h
#define vtkConfocalPhantomSource_h

#include "ConfocalDVRFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

namespace confocal
{
namespace filters // (nested the C++11 way: VTK 9.1's wrapper parser does not know C++17's)
{
class PhantomModel;
struct PhantomParameters;
}
}

class CONFOCALDVRFILTERS_EXPORT vtkConfocalPhantomSource : public vtkImageAlgorithm
{
public:
  static vtkConfocalPhantomSource* New();
  vtkTypeMacro(vtkConfocalPhantomSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Presets: "paramecium-18", "tobacco-100", "paramecium-56", "euplotes-2x27" (the paper's
   * four data sets) and "sphere", "cube" (analytic 64^3 volumes). SetPreset() sets every
   * parameter; an unknown name is an error and changes nothing. GetPreset() is the last preset
   * applied.
   */
  static int GetNumberOfPresets();
  static const char* GetPresetName(int index);
  void SetPreset(const char* name);
  vtkGetStringMacro(Preset);
  ///@}

  ///@{
  /// Voxels along x, y, z (each 1..2^21-1).
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /// Voxel spacing in micrometres (> 0); z is usually 3-8 times x and y.
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  ///@}

  ///@{
  /// Position of voxel (0, 0, 0) in micrometres.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /// 1 (all structures, nucleus brightest), 2 (nucleus; other structures) or 3 (nucleus;
  /// cytoplasm, membrane, filaments; vacuoles).
  vtkSetClampMacro(NumberOfChannels, int, 1, 3);
  vtkGetMacro(NumberOfChannels, int);
  ///@}

  ///@{
  /// VTK_UNSIGNED_CHAR, VTK_UNSIGNED_SHORT (clamped to the type's range) or VTK_FLOAT
  /// (unclamped, unrounded). Other types are an error.
  void SetOutputScalarType(int type);
  vtkGetMacro(OutputScalarType, int);
  void SetOutputScalarTypeToUnsignedChar();
  void SetOutputScalarTypeToUnsignedShort();
  void SetOutputScalarTypeToFloat();
  ///@}

  enum SceneKind
  {
    CELLS = 0,
    SPHERE = 1,
    CUBE = 2
  };
  ///@{
  /// CELLS (random cells), SPHERE (a ball of density 1, radius 3/8 of the smallest side of the
  /// volume, at its centre) or CUBE (an axis-aligned cube of density 1, side 1/2 of it).
  vtkSetClampMacro(Scene, int, CELLS, CUBE);
  vtkGetMacro(Scene, int);
  void SetSceneToCells() { this->SetScene(CELLS); }
  void SetSceneToSphere() { this->SetScene(SPHERE); }
  void SetSceneToCube() { this->SetScene(CUBE); }
  ///@}

  ///@{
  /// Number of cells (0..64).
  vtkSetClampMacro(NumberOfCells, int, 0, 64);
  vtkGetMacro(NumberOfCells, int);
  ///@}

  enum ArrangementKind
  {
    RANDOM = 0,
    PAIR = 1
  };
  ///@{
  /// RANDOM: cells placed at random overlapping by at most MaximumOverlap; PAIR: the first two
  /// side by side with overlapping anterior ends (the paper's Paramecium), others at random.
  vtkSetClampMacro(CellArrangement, int, RANDOM, PAIR);
  vtkGetMacro(CellArrangement, int);
  void SetCellArrangementToRandom() { this->SetCellArrangement(RANDOM); }
  void SetCellArrangementToPair() { this->SetCellArrangement(PAIR); }
  ///@}

  ///@{
  /// Ranges of the cells' semi-axes in micrometres: long axis, width, height (0 < min <= max).
  vtkSetVector3Macro(CellSemiAxesMinimum, double);
  vtkGetVector3Macro(CellSemiAxesMinimum, double);
  vtkSetVector3Macro(CellSemiAxesMaximum, double);
  vtkGetVector3Macro(CellSemiAxesMaximum, double);
  ///@}

  ///@{
  /// Largest angle of a cell's axes out of the xy plane, degrees (0..90).
  vtkSetClampMacro(MaximumTilt, double, 0.0, 90.0);
  vtkGetMacro(MaximumTilt, double);
  ///@}

  ///@{
  /// Largest overlap of two randomly placed cells, fraction of the smaller one's volume (0..1).
  vtkSetClampMacro(MaximumOverlap, double, 0.0, 1.0);
  vtkGetMacro(MaximumOverlap, double);
  ///@}

  ///@{
  /// Thickness of the bright membrane shell, micrometres (0..100).
  vtkSetClampMacro(MembraneThickness, double, 0.0, 100.0);
  vtkGetMacro(MembraneThickness, double);
  ///@}

  ///@{
  /// Vacuoles and filaments per cell (0..200 each); filament radius in micrometres.
  vtkSetClampMacro(VacuolesPerCell, int, 0, 200);
  vtkGetMacro(VacuolesPerCell, int);
  vtkSetClampMacro(FilamentsPerCell, int, 0, 200);
  vtkGetMacro(FilamentsPerCell, int);
  vtkSetClampMacro(FilamentRadius, double, 0.01, 100.0);
  vtkGetMacro(FilamentRadius, double);
  ///@}

  ///@{
  /// Gaussian PSF standard deviations in micrometres, lateral and axial (0..100; 0 = none).
  vtkSetClampMacro(PsfSigmaXY, double, 0.0, 100.0);
  vtkGetMacro(PsfSigmaXY, double);
  vtkSetClampMacro(PsfSigmaZ, double, 0.0, 100.0);
  vtkGetMacro(PsfSigmaZ, double);
  ///@}

  ///@{
  /// Sub-samples per voxel along x, y, z (1..8): the density is sampled on this finer lattice
  /// and reduced by the PSF (z only without PSF along z, which is integrated exactly).
  vtkSetVector3Macro(Subsamples, int);
  vtkGetVector3Macro(Subsamples, int);
  ///@}

  ///@{
  /// Background offset in counts (0..1e9): the clean value of empty space.
  vtkSetClampMacro(Background, double, 0.0, 1e9);
  vtkGetMacro(Background, double);
  ///@}

  ///@{
  /// Counts above Background of density 1 (nucleus interior) (0..1e9).
  vtkSetClampMacro(Signal, double, 0.0, 1e9);
  vtkGetMacro(Signal, double);
  ///@}

  ///@{
  /// Signal-to-noise ratio at density 1: Signal / noise standard deviation (0.01..1e6).
  vtkSetClampMacro(SNR, double, 0.01, 1e6);
  vtkGetMacro(SNR, double);
  ///@}

  ///@{
  /// Standard deviation of the Gaussian read-out noise, counts (0..1e6).
  vtkSetClampMacro(ReadNoise, double, 0.0, 1e6);
  vtkGetMacro(ReadNoise, double);
  ///@}

  ///@{
  /// Noise on (default) or off (the clean volume).
  vtkSetMacro(Noise, vtkTypeBool);
  vtkGetMacro(Noise, vtkTypeBool);
  vtkBooleanMacro(Noise, vtkTypeBool);
  ///@}

  ///@{
  /// Seed of geometry and noise (0..VTK_INT_MAX).
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// Independent noise draws over the same geometry and clean volume (0..VTK_INT_MAX).
  vtkSetClampMacro(NoiseRealization, int, 0, VTK_INT_MAX);
  vtkGetMacro(NoiseRealization, int);
  ///@}

  ///@{
  /**
   * Ground truth of the current parameters (the scene is rebuilt when they change).
   * GetCellEllipsoid(): centre (um), semi-axes (um) and rotation (row-major; column j is the
   * direction of semi-axis j) of a cell's boundary; false for an invalid index.
   * EvaluateSignedDistance(): distance in um from a point to the nearest cell boundary
   * (any cell's surface), negative inside a cell (for the sphere and cube scenes: their surface).
   * EvaluateCleanIntensity(): unblurred clean intensity (counts) of a channel at a point.
   * GetNoiseGain(): counts per photon of the Poisson noise (0: Gaussian noise only).
   */
  int GetNumberOfGeneratedCells();
  bool GetCellEllipsoid(int cell, double center[3], double semiAxes[3], double rotation[9]);
  double EvaluateSignedDistance(double x, double y, double z);
  double EvaluateCleanIntensity(int channel, double x, double y, double z);
  double GetNoiseGain();
  ///@}

#ifndef __VTK_WRAP__
  /// The VTK-free model of the current parameters (rebuilt when they change); nullptr if the
  /// parameters are invalid. Owned by this source.
  const confocal::filters::PhantomModel* GetModel();
  /// All parameters at once.
  confocal::filters::PhantomParameters GetParameters() const;
  void SetParameters(const confocal::filters::PhantomParameters& parameters);
#endif

protected:
  vtkConfocalPhantomSource();
  ~vtkConfocalPhantomSource() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* Preset = nullptr;
  int Dimensions[3];
  double Spacing[3];
  double Origin[3];
  int NumberOfChannels;
  int OutputScalarType;
  int Scene;
  int NumberOfCells;
  int CellArrangement;
  double CellSemiAxesMinimum[3];
  double CellSemiAxesMaximum[3];
  double MaximumTilt;
  double MaximumOverlap;
  double MembraneThickness;
  int VacuolesPerCell;
  int FilamentsPerCell;
  double FilamentRadius;
  double PsfSigmaXY;
  double PsfSigmaZ;
  int Subsamples[3];
  double Background;
  double Signal;
  double SNR;
  double ReadNoise;
  vtkTypeBool Noise;
  int Seed;
  int NoiseRealization;

private:
  vtkConfocalPhantomSource(const vtkConfocalPhantomSource&) = delete;
  void operator=(const vtkConfocalPhantomSource&) = delete;

  struct vtkInternals;
  vtkInternals* Internals;
};

#endif
