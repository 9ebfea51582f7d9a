<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- The synthetic confocal stack (vtkConfocalPhantomSource, docs/phantom.md). -->
    <SourceProxy name="ConfocalPhantom" class="vtkConfocalPhantomSource" label="Confocal Phantom">
      <Documentation
        long_help="Synthetic confocal z-stack with a known clean volume and geometry."
        short_help="Synthetic confocal z-stack (cells, PSF, Poisson and Gaussian noise).">
        Cells (ellipsoids) with nucleus, micronucleus, vacuoles, membrane and filaments, blurred
        by an anisotropic Gaussian point-spread function, with Poisson (photon) and Gaussian
        (read-out) noise. Lengths in micrometres, intensities in counts. With Noise off the
        output is the clean volume of the same parameters (the ground truth of quality
        measurements). The output is the same for any number of threads. A Preset sets every
        parameter; the other properties change it afterwards.
      </Documentation>

      <StringVectorProperty name="Preset" command="SetPreset" number_of_elements="1"
                            default_values="paramecium-18">
        <StringListDomain name="list">
          <String value="paramecium-18"/>
          <String value="tobacco-100"/>
          <String value="paramecium-56"/>
          <String value="euplotes-2x27"/>
          <String value="sphere"/>
          <String value="cube"/>
        </StringListDomain>
        <Documentation>
          Sets every parameter to one of the paper's data sets (paramecium-18: 490 x 490 x 18
          8-bit grey; tobacco-100: 800 x 800 x 100 RGB, SNR 2.5; paramecium-56: 1600 x 1600 x 56
          RGB; euplotes-2x27: 450 x 460 x 27, two 16-bit channels) or to an analytic volume
          (sphere, cube: 64^3 8-bit, 200 inside, 0 outside, no blur, no noise).
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="3"
                         default_values="490 490 18">
        <IntRangeDomain name="range" min="1 1 1" max="2097151 2097151 2097151"/>
        <Documentation>Number of voxels along x, y and z.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="3"
                            default_values="0.4 0.4 2.5">
        <DoubleRangeDomain name="range" min="1e-6 1e-6 1e-6"/>
        <Documentation>Voxel spacing in micrometres (z usually 3-8 times x and y).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3"
                            default_values="0 0 0" panel_visibility="advanced">
        <Documentation>Position of voxel (0, 0, 0) in micrometres.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfChannels" label="Channels" command="SetNumberOfChannels"
                         number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="3"/>
        <Documentation>
          1: all structures in one grey channel, nucleus brightest; 2: nucleus and micronucleus
          (channel 0), other structures (channel 1); 3: nucleus (red), cytoplasm, membrane and
          filaments (green), vacuoles (blue).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutputScalarType" label="Bit Depth"
                         command="SetOutputScalarType" number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="3" text="8-bit"/>
          <Entry value="5" text="16-bit"/>
          <Entry value="10" text="32-bit float"/>
        </EnumerationDomain>
        <Documentation>
          Sample type: unsigned 8 or 16 bits (values rounded and clamped to the type's range)
          or float (neither rounded nor clamped).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Noise" command="SetNoise" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Poisson and read-out noise on; off gives the clean volume (same geometry, blur,
          background, scaling and type).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SNR" command="SetSNR" number_of_elements="1"
                            default_values="8">
        <DoubleRangeDomain name="range" min="0.01" max="1000000"/>
        <Documentation>
          Signal-to-noise ratio at full-scale signal (density 1, e.g. a nucleus interior):
          Signal divided by the noise standard deviation there (Poisson and read-out noise).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ReadNoise" command="SetReadNoise" number_of_elements="1"
                            default_values="2.5">
        <DoubleRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Standard deviation of the Gaussian read-out noise, counts.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Background" command="SetBackground" number_of_elements="1"
                            default_values="12">
        <DoubleRangeDomain name="range" min="0" max="1000000000"/>
        <Documentation>Background offset, counts: the clean value of empty space.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Signal" command="SetSignal" number_of_elements="1"
                            default_values="200">
        <DoubleRangeDomain name="range" min="0" max="1000000000"/>
        <Documentation>Counts above the background at density 1 (nucleus interior).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>Seed of the geometry and of the noise.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NoiseRealization" command="SetNoiseRealization"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>
          Selects an independent noise draw over the same geometry and clean volume.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="PsfSigmaXY" label="PSF Sigma XY" command="SetPsfSigmaXY"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          Lateral standard deviation of the Gaussian point-spread function, micrometres (0: no
          blur along x and y).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PsfSigmaZ" label="PSF Sigma Z" command="SetPsfSigmaZ"
                            number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          Axial standard deviation of the point-spread function, micrometres (usually 2-3 times
          the lateral one; 0: no blur along z).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Scene" command="SetScene" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cells"/>
          <Entry value="1" text="Sphere"/>
          <Entry value="2" text="Cube"/>
        </EnumerationDomain>
        <Documentation>
          Cells, or one ball (radius 3/8 of the smallest side of the volume) or one cube (side
          1/2 of it) of density 1 at the centre of the volume.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfCells" label="Cells" command="SetNumberOfCells"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>Number of cells.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="CellArrangement" command="SetCellArrangement"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Random"/>
          <Entry value="1" text="Pair"/>
        </EnumerationDomain>
        <Documentation>
          Random: cells at random places, overlapping by at most Maximum Overlap. Pair: the
          first two cells side by side with overlapping anterior ends (a single cell is
          centred), the others at random.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="CellSemiAxesMinimum" command="SetCellSemiAxesMinimum"
                            number_of_elements="3" default_values="58 16 11"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-3 1e-3 1e-3"/>
        <Documentation>Smallest semi-axes of a cell (long axis, width, height), micrometres.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CellSemiAxesMaximum" command="SetCellSemiAxesMaximum"
                            number_of_elements="3" default_values="66 19 12.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-3 1e-3 1e-3"/>
        <Documentation>Largest semi-axes of a cell, micrometres.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumTilt" command="SetMaximumTilt" number_of_elements="1"
                            default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="90"/>
        <Documentation>Largest angle of a cell's axes out of the xy plane, degrees.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumOverlap" command="SetMaximumOverlap"
                            number_of_elements="1" default_values="0.05"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Largest overlap of two randomly placed cells, fraction of the smaller one's volume.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MembraneThickness" command="SetMembraneThickness"
                            number_of_elements="1" default_values="1.2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Thickness of the bright membrane shell, micrometres.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="VacuolesPerCell" command="SetVacuolesPerCell"
                         number_of_elements="1" default_values="18" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="200"/>
        <Documentation>Dark vacuoles (spheres) per cell.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FilamentsPerCell" command="SetFilamentsPerCell"
                         number_of_elements="1" default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="200"/>
        <Documentation>Filaments (thin tubes along smooth curves) per cell.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="FilamentRadius" command="SetFilamentRadius"
                            number_of_elements="1" default_values="0.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>Radius of the filaments, micrometres.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Subsamples" command="SetSubsamples" number_of_elements="3"
                         default_values="2 2 1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1 1 1" max="8 8 8"/>
        <Documentation>
          Sub-samples per voxel along x, y (and z when PSF Sigma Z is 0): the density is
          sampled on this finer lattice before the blur.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Confocal"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
