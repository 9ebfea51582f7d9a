<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- "Confocal Volume": ParaView's image volume representation with vtkConfocalVolumeMapper
         (docs/paraview.md). It shares the Volume representation's properties (colour map,
         opacity, Shade, Ambient, Diffuse, Specular, SpecularPower) and adds the paper's. -->
    <RepresentationProxy name="ConfocalVolumeRepresentation"
                         class="vtkConfocalVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation short_help="The paper's CPU ray caster in the render view.">
        Volume rendering with the paper's method (Martisek): the camera of the view, the colour
        map and opacity of the Color Map Editor, Phong shading from the view's lights, and the
        paper's modes, traversals, transparency model and Hanning neighbourhood filter.
      </Documentation>
      <IntVectorProperty name="ConfocalMode" command="SetConfocalMode" number_of_elements="1"
                         default_values="4" label="Mode">
        <EnumerationDomain name="enum">
          <Entry value="0" text="FIP (first above threshold)"/>
          <Entry value="1" text="MIP (maximum)"/>
          <Entry value="2" text="SIP (sum)"/>
          <Entry value="3" text="AIP (average)"/>
          <Entry value="4" text="BtF (back-to-front compositing, eq. 5)"/>
          <Entry value="5" text="FtB (front-to-back compositing, eq. 6)"/>
        </EnumerationDomain>
        <Documentation>What a ray gives (the paper's projections and compositing).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ConfocalTraversal" command="SetConfocalTraversal"
                         number_of_elements="1" default_values="0" label="Traversal">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Bresenham (the paper's 3D line)"/>
          <Entry value="1" text="Exact (every voxel crossed)"/>
          <Entry value="2" text="Trilinear"/>
        </EnumerationDomain>
        <Documentation>How a ray visits the voxels (§3.1), or trilinear sampling.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConfocalSampleDistance" command="SetConfocalSampleDistance"
                            number_of_elements="1" default_values="1" label="Sample Distance"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1000"/>
        <Documentation>The trilinear traversal's step, in units of the smallest spacing.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ConfocalOpacityModel" command="SetConfocalOpacityModel"
                         number_of_elements="1" default_values="0" label="Opacity">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper (threshold and transparency)"/>
          <Entry value="1" text="Opacity map (Color Map Editor)"/>
        </EnumerationDomain>
        <Documentation>
          Compositing: the paper's transparency model (samples above Threshold have
          Transparency) or the opacity map of the Color Map Editor (per Scalar Opacity Unit
          Distance).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConfocalThreshold" command="SetConfocalThreshold"
                            number_of_elements="1" default_values="0.15" label="Threshold">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Samples count when their value, normalised to [0, 1] by the channel's data range, is
          above this (FIP and the paper's transparency model).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConfocalTransparency" command="SetConfocalTransparency"
                            number_of_elements="1" default_values="0.85" label="Transparency">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>t of the paper's transparency model, per sample.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConfocalBackgroundIntensity"
                            command="SetConfocalBackgroundIntensity" number_of_elements="1"
                            default_values="0" label="Background Intensity">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>I0 of eq. 5-6: light entering from behind the stack.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConfocalExposure" command="SetConfocalExposure"
                            number_of_elements="1" default_values="0" label="Exposure">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          The factor of the drawn light; 0 is automatic (each still frame's 99.9th percentile
          white, kept while turning).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ConfocalNeighbourhoodSize" command="SetConfocalNeighbourhoodSize"
                         number_of_elements="1" default_values="0" label="Hanning n">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>
          The paper's neighbourhood filter (eq. 14-16): (2n+1)^3 voxels around each sample,
          weighted by a Hanning window of their distance from the ray; 0 turns it off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConfocalActivityRadius" command="SetConfocalActivityRadius"
                            number_of_elements="1" default_values="3" label="Hanning r_max">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          The filter's radius r_max, in the units of Hanning Units (by default units of the
          smallest spacing).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ConfocalFilterUnits" command="SetConfocalFilterUnits"
                         number_of_elements="1" default_values="0" label="Hanning Units">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Physical"/>
          <Entry value="1" text="Voxel"/>
        </EnumerationDomain>
        <Documentation>
          The units of the filter's distances and of r_max: physical (default; r_max in units
          of the smallest spacing) or voxel indices (a neighbour one slice away is 1 away).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ConfocalFilterInterpolation" command="SetConfocalFilterInterpolation"
                         number_of_elements="1" default_values="1" label="Hanning Interpolation">
        <BooleanDomain name="bool"/>
        <Documentation>
          Voxel traversals read the filtered field at the ray's point between coarse slices
          (on, the default) or at the visited voxel's centre (off).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ConfocalFilterMethod" command="SetConfocalFilterMethod"
                         number_of_elements="1" default_values="2" label="Hanning Method">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact (per-sample sums)"/>
          <Entry value="1" text="Fast (volume filtered per view direction)"/>
          <Entry value="2" text="Automatic (fast, or exact where it costs less)"/>
        </EnumerationDomain>
        <Documentation>The filter's path (the fast one is exact in parallel projection;
          automatic takes the exact one where it costs less: few rays, as in a small view or an
          interactive preview of a new direction).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConfocalFilteredVolumeMemoryLimit"
                            command="SetConfocalFilteredVolumeMemoryLimit"
                            number_of_elements="1" default_values="256"
                            label="Hanning Memory Limit (MiB)" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/> <!-- no max: a text field, not a slider -->
        <Documentation>
          Fast Hanning filter: the most memory (MiB) its filtered volume keeps between bands of
          image rows, per process; bricks beyond it are freed and filtered again if needed (the
          same picture, more time). 0: no limit. Default 256.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConfocalMaximumImageSampleDistance"
                            command="SetConfocalMaximumImageSampleDistance"
                            number_of_elements="1" default_values="8"
                            label="Interactive Pixels Per Ray" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="64"/>
        <Documentation>
          While the camera moves, at most this many pixels (across) per ray, chosen from the
          last frames' cost to follow the mouse; still frames cast one ray per pixel.
        </Documentation>
      </DoubleVectorProperty>
    </RepresentationProxy>

    <!-- "Confocal Picture": a rendered image (the Confocal Volume Rendering filter's output)
         drawn as confocal-render's picture: channels windowed and coloured, no colour map. -->
    <RepresentationProxy name="ConfocalPictureRepresentation"
                         class="vtkConfocalPictureRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="ImageSliceRepresentation">
      <Documentation short_help="A rendered image, drawn as the picture.">
        The image's channels windowed (0.1th to 99.9th percentile) and mixed in their colours,
        drawn directly (no colour map), as confocal-render writes its pictures.
      </Documentation>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <Documentation>
        Adds "Confocal Volume" and "Confocal Picture" to the representations of image data.
      </Documentation>
      <RepresentationType subproxy="ConfocalVolumeRepresentation" text="Confocal Volume"/>
      <RepresentationType subproxy="ConfocalPictureRepresentation" text="Confocal Picture"/>
      <SubProxy>
        <Proxy name="ConfocalPictureRepresentation" proxygroup="representations"
               proxyname="ConfocalPictureRepresentation"/>
        <ShareProperties subproxy="SliceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
          <Exception name="MapScalars"/>
        </ShareProperties>
      </SubProxy>
      <SubProxy>
        <Proxy name="ConfocalVolumeRepresentation" proxygroup="representations"
               proxyname="ConfocalVolumeRepresentation"/>
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Confocal Volume Rendering">
            <Property name="ConfocalMode"/>
            <Property name="ConfocalTraversal"/>
            <Property name="ConfocalSampleDistance"/>
            <Property name="ConfocalOpacityModel"/>
            <Property name="ConfocalThreshold"/>
            <Property name="ConfocalTransparency"/>
            <Property name="ConfocalBackgroundIntensity"/>
            <Property name="ConfocalExposure"/>
            <!-- ParaView's Shade widget is shown for its own Volume type only: ours is the
                 same property (shared). -->
            <Property name="Shade" exposed_name="ConfocalShade"/>
            <Property name="ConfocalNeighbourhoodSize"/>
            <Property name="ConfocalActivityRadius"/>
            <Property name="ConfocalFilterUnits"/>
            <Property name="ConfocalFilterInterpolation"/>
            <Property name="ConfocalFilterMethod"/>
            <Property name="ConfocalFilteredVolumeMemoryLimit"/>
            <Property name="ConfocalMaximumImageSampleDistance"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Confocal Volume"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
