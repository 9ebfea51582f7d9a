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
  </ProxyGroup>
</ServerManagerConfiguration>
