<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ConfocalIntensityProjection" class="vtkIntensityProjectionFilter"
                 label="Confocal Intensity Projection">
      <Documentation
          long_help="First, maximum, summed or average intensity projection of a confocal stack along an axis."
          short_help="FIP, MIP, SIP or AIP along x, y or z (the paper's Fig. 6).">
        Reduces every column of voxels along the chosen axis to one value: FIP, the first value
        above the threshold; MIP, the maximum; SIP, the sum (output double, no overflow); AIP,
        the mean over the slab. Every channel is projected on its own. The output is the input
        with the axis collapsed to one slice at the centre of the slab, in the volume's
        physical frame.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A confocal stack (vtkImageData with point scalars).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="FIP (first above threshold)"/>
          <Entry value="1" text="MIP (maximum)"/>
          <Entry value="2" text="SIP (sum)"/>
          <Entry value="3" text="AIP (average)"/>
        </EnumerationDomain>
        <Documentation>The reduction along each column.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Axis" command="SetAxis" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="X"/>
          <Entry value="1" text="Y"/>
          <Entry value="2" text="Z"/>
        </EnumerationDomain>
        <Documentation>The axis the columns run along.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SlabRange" command="SetSlabRange" number_of_elements="2"
                         default_values="-2147483648 2147483647">
        <Documentation>
          First and last slice (extent indices along the axis) to reduce; clipped to the
          input. The default covers the whole stack.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Threshold" command="SetThreshold" number_of_elements="1"
                            default_values="0">
        <Documentation>FIP: a value counts when strictly above the threshold (data units).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FromHighEnd" command="SetFromHighEnd" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>FIP: walk the columns from the last slice instead of the first.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Confocal"/>
      </Hints>
    </SourceProxy>

    <!-- The paper's neighbourhood filter along one direction (vtkHanningLineFilter). -->
    <SourceProxy name="ConfocalHanningLineFilter" class="vtkHanningLineFilter"
                 label="Confocal Hanning Line Filter">
      <Documentation
          long_help="The paper's Hanning neighbourhood filter (eq. 14-16) along one direction: a stack in, the filtered stack out."
          short_help="Hanning-window neighbourhood filter along a direction (eq. 14-16).">
        Every voxel P becomes the mean of the (2n+1)^3 voxels V around it, each weighted by
        1/2 (1 + cos(pi d / r)) of its distance d from the line through P along Direction (0 at
        d &gt;= r): a low-pass filter across the line, a box of 2n+1 voxels along it. This is
        what the volume renderer's NeighbourhoodSize applies along its rays; here the filtered
        volume can be looked at, saved or rendered by any ParaView representation. The output
        is float, one component per channel.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A confocal stack (image data with point scalars, any channels).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Direction" command="SetDirection" number_of_elements="3"
                            default_values="0 0 1">
        <Documentation>
          The line direction p of eq. 14, world coordinates, non-zero (the default, the
          microscope's optical axis z).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NeighbourhoodSize" command="SetNeighbourhoodSize"
                         number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>n: the (2n+1)^3 voxels around each voxel, 0 to 8. Default 3 (the paper's).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ActivityRadius" command="SetActivityRadius"
                            number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          r_max of eq. 15 in voxels (units of the smallest spacing); 0 leaves the input
          unchanged. Default 3 (the paper's).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ValueRange" command="SetValueRange" number_of_elements="2"
                            default_values="0 0">
        <Documentation>
          Empty (high &lt;= low, the default): the output in the input's units. Otherwise raw
          [low, high] is mapped to [0, 1] first, as by the renderer's ValueRange.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Confocal"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
