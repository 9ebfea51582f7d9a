<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ConfocalIntensityProjection" class="vtkIntensityProjectionFilter"
                 label="Confocal Intensity Projection">
      <Documentation short_help="FIP, MIP, SIP or AIP of a confocal stack along an axis.">
        Placeholder while the filter is written.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
      </InputProperty>
      <Hints>
        <ShowInMenu category="Confocal"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
