/**
 * @class vtkConfocalChannelRanges
 * @brief Every channel's finite value range of a stack's scalars in one threaded pass.
 *
 * vtkDataArray::GetFiniteRange took 2.3 s for the three channels of an 800 x 800 x 100 8-bit
 * stack (one thread): longer than rendering it. This reads a contiguous array of a numeric type
 * once for all channels (confocalChannelRanges.h, vtkSMPTools over fixed chunks), and falls back
 * to GetFiniteRange for any other array.
 */
#ifndef vtkConfocalChannelRanges_h
#define vtkConfocalChannelRanges_h

#include "ConfocalDVRCommonModule.h" // for export macro

class vtkDataArray;

class CONFOCALDVRCOMMON_EXPORT vtkConfocalChannelRanges
{
public:
  /// ranges[2 c], ranges[2 c + 1]: the smallest and largest finite value of component c (of all
  /// the array's components); low > high for a component without finite values.
  static void Compute(vtkDataArray* scalars, double* ranges);
};

#endif
