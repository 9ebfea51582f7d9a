<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- The CPU ray caster (vtkConfocalRayCastFilter, docs/rendering.md): volume in, image out. -->
    <SourceProxy name="ConfocalVolumeRendering" class="vtkConfocalRayCastFilter"
                 label="Confocal Volume Rendering">
      <Documentation
          long_help="Direct volume rendering of a confocal stack on the CPU: FIP, MIP, SIP, AIP along the camera's rays, back-to-front and front-to-back compositing, Phong shading."
          short_help="CPU direct volume rendering (the paper's DVR) to a 2D image.">
        Casts one ray per pixel of an OutputSize image through the volume, from a camera of its
        own (the plain properties Position, FocalPoint, ViewUp, ViewAngle, ParallelScale,
        ParallelProjection, or AutomaticCamera, the default view from +z framing the whole
        stack). The output is a 2D image: "Intensity" (one component per channel, normalised
        units), "RGBA" (the channels mixed in their colours, alpha the opacity) and, with
        ComputeDepth, "Depth". Shown in a render view it is drawn as the picture (the
        representation Confocal Picture, its default: the channels windowed and mixed in their
        colours as confocal-render's PNG, no colour map, 2D interaction); the Python module
        confocaldvr (embedded in the plugin) copies a view's camera to the renderer
        (confocaldvr.set_camera_from_view) and shows the RGBA array itself pixel for pixel
        (confocaldvr.paraview.show_image). Values are normalised per channel
        by ValueRange (empty: each channel's data range) to [0, 1]; Threshold, the background
        light and the transfer functions are in these units.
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
        <Documentation>
          A confocal stack: image data whose active point scalars ("Intensity" for stacks of
          the Confocal Stack Reader and the Confocal Phantom) have any numeric type and 1 to 8
          components (channels), any spacing (micrometres), origin and direction.
        </Documentation>
      </InputProperty>

      <!-- Image and mode -->
      <IntVectorProperty name="OutputSize" command="SetOutputSize" number_of_elements="2"
                         default_values="512 512">
        <IntRangeDomain name="range" min="1 1" max="32768 32768"/>
        <Documentation>Width and height of the rendered image, pixels (1 to 32768 each).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="0" text="FIP (first above threshold)"/>
          <Entry value="1" text="MIP (maximum)"/>
          <Entry value="2" text="SIP (sum)"/>
          <Entry value="3" text="AIP (average)"/>
          <Entry value="4" text="BtF (back-to-front compositing, eq. 5)"/>
          <Entry value="5" text="FtB (front-to-back compositing, eq. 6)"/>
        </EnumerationDomain>
        <Documentation>
          What a ray gives: FIP, the first sample above Threshold; MIP, the maximum; SIP, the sum
          of value x length (world units); AIP, SIP divided by the ray's length in the volume;
          BtF and FtB, the paper's compositing with light BackgroundIntensity entering from
          behind (both give the same image to rounding; FtB stops rays early).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ValueRange" command="SetValueRange" number_of_elements="2"
                            default_values="0 0">
        <Documentation>
          Raw voxel values [low, high] mapped to [0, 1] for every channel (e.g. 0 4095 for
          12-bit data). Empty (high &lt;= low, the default 0 0): each channel uses its own data
          range, so that a dim channel is as visible as a bright one.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Threshold" command="SetThreshold" number_of_elements="1"
                            default_values="0.15">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          FIP and the transparency model count only samples whose normalised value is strictly
          above this (0 to 1). The default 0.15 hides the phantom's background noise.
        </Documentation>
      </DoubleVectorProperty>

      <!-- Traversal -->
      <IntVectorProperty name="Traversal" command="SetTraversal" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Bresenham (the paper's 3D line)"/>
          <Entry value="1" text="Exact (every voxel crossed)"/>
          <Entry value="2" text="Trilinear (uniform samples)"/>
        </EnumerationDomain>
        <Documentation>
          How a ray visits the volume: Bresenham, one voxel per step along the driving axis
          (section 3.1, eq. 8-10); Exact, every voxel the ray crosses with its chord length (the
          intersection algorithm); Trilinear, samples every SampleDistance with trilinear
          interpolation.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SampleDistance" command="SetSampleDistance"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.001" max="1000"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Traversal" value="2"/>
        </Hints>
        <Documentation>
          Trilinear traversal: the step along the ray in units of the smallest voxel spacing
          (at least 0.001).
        </Documentation>
      </DoubleVectorProperty>

      <!-- Compositing -->
      <IntVectorProperty name="OpacityModel" command="SetOpacityModel" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Transparency (the paper's)"/>
          <Entry value="1" text="Transfer function"/>
        </EnumerationDomain>
        <Documentation>
          Compositing modes: where opacity comes from. Transparency: every sample above
          Threshold has transparency Transparency and emits its value; the others are skipped.
          Transfer function: OpacityTransferFunction gives the opacity per unit length (per
          micrometre) of a normalised value; a sample of length l has opacity 1 - (1 - a)^l.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Transparency" command="SetTransparency"
                            number_of_elements="1" default_values="0.85">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="OpacityModel" value="0"/>
        </Hints>
        <Documentation>
          Transparency model: the transparency t of one sample above the threshold, 0 to 1
          (0.85 in the paper's figures).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BackgroundIntensity" command="SetBackgroundIntensity"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>
          I0 of eq. 5-6: light entering the volume from behind, normalised units (0.2 in the
          paper's Fig. 15 and 17).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="EmissionModel" command="SetEmissionModel" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Value"/>
          <Entry value="1" text="Unit"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="OpacityModel" value="1"/>
        </Hints>
        <Documentation>
          Transfer-function model: a sample emits its normalised value (Value) or 1 (Unit),
          times its opacity.
        </Documentation>
      </IntVectorProperty>
      <ProxyProperty name="OpacityTransferFunction"
                     command="SetOpacityTransferFunctionForAllChannels"
                     panel_widget="transfer_function_editor">
        <ProxyListDomain name="proxy_list">
          <Proxy group="piecewise_functions" name="PiecewiseFunction"/>
        </ProxyListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="OpacityModel" value="1"/>
        </Hints>
        <Documentation>
          Transfer-function model: opacity per micrometre as a function of the normalised value
          (0 to 1), the same for every channel. The default, points (0, 0) and (1, 1), is the
          renderer's own default a(v) = v. In Python:
          dvr.OpacityTransferFunction.Points = [0, 0, 0.5, 0, 0.2, 0, 0.5, 0, 1, 2, 0.5, 0]
          (value, opacity, midpoint, sharpness per point).
        </Documentation>
      </ProxyProperty>
      <ProxyProperty name="ColorTransferFunction" command="SetColorTransferFunctionForAllChannels"
                     panel_visibility="never">
        <ProxyGroupDomain name="groups">
          <Group name="lookup_tables"/>
        </ProxyGroupDomain>
        <Documentation>
          Transfer-function model, optional: RGB as a function of the normalised value (0 to
          1), replacing the channel colours. Empty by default. In Python:
          lut = GetColorTransferFunction('dvr'); lut.RGBPoints = [0, 0, 0, 1, 1, 1, 1, 0];
          dvr.ColorTransferFunction = lut.
        </Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="ChannelColors" command="SetChannelColor"
                            clean_command="RemoveAllChannelColors" repeat_command="1"
                            use_index="1" number_of_elements_per_command="3"
                            number_of_elements="0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>
          The RGB colour (0 to 1) of channels 0, 1, ... in the RGBA output, three numbers per
          channel. Channels without one use the stack's colours (an ImageJ LUT, a palette, an LSM
          or OME colour), else the defaults: grey for one channel; red, green for two; red,
          green, blue for three.
        </Documentation>
      </DoubleVectorProperty>

      <!-- Camera -->
      <IntVectorProperty name="AutomaticCamera" command="SetAutomaticCamera"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          On: every rendering uses the default view of the input, from +z looking down -z at
          the centre of the stack, view-up +y, far enough to see all of it (ViewAngle and
          ParallelProjection are kept). Off: Position, FocalPoint, ViewUp and ParallelScale.
          confocaldvr.set_camera_from_view(renderer, view) turns it off and copies a view's
          camera.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Position" command="SetPosition" number_of_elements="3"
                            default_values="0 0 1">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="AutomaticCamera" value="0"/>
        </Hints>
        <Documentation>
          The eye, world coordinates (micrometres). It may be inside the volume: the rays start
          at the eye.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FocalPoint" command="SetFocalPoint" number_of_elements="3"
                            default_values="0 0 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="AutomaticCamera" value="0"/>
        </Hints>
        <Documentation>The point looked at, world coordinates (micrometres).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewUp" command="SetViewUp" number_of_elements="3"
                            default_values="0 1 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="AutomaticCamera" value="0"/>
        </Hints>
        <Documentation>
          The up direction of the image (orthogonalised against the view direction; must not
          be parallel to it).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewAngle" command="SetViewAngle" number_of_elements="1"
                            default_values="30">
        <DoubleRangeDomain name="range" min="0.01" max="179.99"/>
        <Documentation>
          Central projection (eq. 7): the vertical view angle, degrees, strictly between 0 and
          180 (the paper uses 10 to 40).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ParallelProjection" command="SetParallelProjection"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Parallel instead of central projection.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ParallelScale" command="SetParallelScale"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-9"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="AutomaticCamera" value="0"/>
        </Hints>
        <Documentation>
          Parallel projection: half the height of the view, world units (micrometres), &gt; 0.
        </Documentation>
      </DoubleVectorProperty>

      <!-- Shading -->
      <IntVectorProperty name="Shade" command="SetShade" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Compositing modes: Phong illumination (eq. 1) of every sample, normals from central
          differences of the volume (eq. 11-13). The projections ignore it.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AmbientLightIntensity" command="SetAmbientLightIntensity"
                            number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Ia of eq. 1, the ambient light, &gt;= 0 (0.2 in the paper).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Ambient" command="SetAmbient" number_of_elements="1"
                            default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>a of eq. 1, the ambient reflection coefficient, 0 to 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Diffuse" command="SetDiffuse" number_of_elements="1"
                            default_values="0.4">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>d of eq. 1, the diffuse reflection coefficient, 0 to 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Specular" command="SetSpecular" number_of_elements="1"
                            default_values="0.4">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>s of eq. 1, the specular reflection coefficient, 0 to 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpecularPower" command="SetSpecularPower"
                            number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" max="1024"/>
        <Documentation>h of eq. 1, the specular exponent, 0 to 1024.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TwoSidedLighting" command="SetTwoSidedLighting"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Normals facing away from the viewer are flipped.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Lights" command="AddLight" clean_command="RemoveAllLights"
                            repeat_command="1" number_of_elements_per_command="5"
                            number_of_elements="0">
        <Documentation>
          The light sources, five numbers each: x, y, z, intensity (&gt;= 0), positional (0: x,
          y, z is the direction towards the light; 1: its position), world coordinates. None (the
          default): one headlight of intensity 1 along the view direction.
        </Documentation>
      </DoubleVectorProperty>

      <!-- The paper's neighbourhood filter (eq. 14-16, docs/hanning.md) -->
      <IntVectorProperty name="NeighbourhoodSize" command="SetNeighbourhoodSize"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>
          The paper's Hanning filter (eq. 14-16): every sample becomes the mean of the
          (2n+1)^3 voxels around it, weighted by a Hanning window of their distance from the
          ray. n from 0 to 8; 0 (the default) turns the filter off; the paper's figures use 3.
          It removes noise and hides low resolution, at a cost that grows with n.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ActivityRadius" command="SetActivityRadius"
                            number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="NeighbourhoodSize" value="0" inverse="1"/>
        </Hints>
        <Documentation>
          r_max of eq. 15: neighbours at this distance from the ray or farther have weight 0.
          In the units of FilterUnits: by default units of the smallest spacing (distances are
          physical, so a voxel one z-slice away counts as s_z / s_min); voxels with Voxel.
          Default 3 (the paper's).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FilterUnits" command="SetFilterUnits" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Physical"/>
          <Entry value="1" text="Voxel"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="NeighbourhoodSize" value="0" inverse="1"/>
        </Hints>
        <Documentation>
          The units of the filter's distances (eq. 14) and of ActivityRadius. Physical (default):
          world distances, ActivityRadius in units of the smallest spacing. Voxel: distances
          between voxel indices, a neighbour one slice away is 1 away however thick the slices
          (the paper's eq. 14 applied to the indices; docs/hanning.md compares the two).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FilterInterpolation" command="SetFilterInterpolation"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="NeighbourhoodSize" value="0" inverse="1"/>
        </Hints>
        <Documentation>
          With the Bresenham or exact traversal: read the filtered field at the ray's point
          between coarse slices (on, the default: no terraces between z-slices) or at the
          visited voxel's centre (off). The trilinear traversal always interpolates.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FilterMethod" command="SetFilterMethod" number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact (every sample)"/>
          <Entry value="1" text="Fast (the volume filtered along the view)"/>
          <Entry value="2" text="Automatic (fast, or exact where it costs less)"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="NeighbourhoodSize" value="0" inverse="1"/>
        </Hints>
        <Documentation>
          Exact: eq. 14-16 summed at every sample along its own ray (the reference, slow).
          Fast: the volume is filtered once along the view direction, brick by brick where rays
          need it, and cached; the same image in parallel projection, within
          FastAngularTolerance of every ray's direction in central projection. Automatic
          (default): fast, or exact where the rays are too few for the blocks they cross (small
          images, blocks far from the eye) so that the exact sums cost less.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FastAngularTolerance" command="SetFastAngularTolerance"
                            number_of_elements="1" default_values="0.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="45"/>
        <Documentation>
          Fast filter, central projection: the largest angle (degrees) between a ray and the
          direction its samples were filtered with (next to the eye: between the directions to
          the voxels' centres and the direction they were filtered with). Default 0.5.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FilteredVolumeMemoryLimit"
                            command="SetFilteredVolumeMemoryLimit" number_of_elements="1"
                            default_values="256" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/> <!-- no max: a text field, not a slider -->
        <Documentation>
          Fast filter: the most memory (MiB) the filtered volume keeps between bands of 16
          image rows, per process. Bricks beyond it are freed, those filtered first first, and
          filtered again if a later ray needs them: the same image, more time. 0: no limit.
          Default 256.
        </Documentation>
      </DoubleVectorProperty>

      <!-- Output and speed -->
      <IntVectorProperty name="ComputeDepth" command="SetComputeDepth" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Adds the array "Depth": the distance from the eye (from the camera plane in parallel
          projection) to the first contributing sample, -1 where there is none.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TerminationTolerance" command="SetTerminationTolerance"
                            number_of_elements="1" default_values="0.0001"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Front-to-back rays stop when what they can still add is below this (normalised units;
          0 never stops them).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="EarlyRayTermination" command="SetEarlyRayTermination"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Rays stop when nothing more can change their pixel (FIP hit, MIP at 1, FtB below
          TerminationTolerance). Off only for testing.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EmptySpaceSkipping" command="SetEmptySpaceSkipping"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Rays jump over 8x8x8 blocks that cannot contribute; the image is the same to rounding.
          Off only for testing.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Image and mode">
        <Property name="OutputSize"/>
        <Property name="Mode"/>
        <Property name="ValueRange"/>
        <Property name="Threshold"/>
      </PropertyGroup>
      <PropertyGroup label="Traversal">
        <Property name="Traversal"/>
        <Property name="SampleDistance"/>
      </PropertyGroup>
      <PropertyGroup label="Compositing and colour">
        <Property name="OpacityModel"/>
        <Property name="Transparency"/>
        <Property name="BackgroundIntensity"/>
        <Property name="EmissionModel"/>
        <Property name="OpacityTransferFunction"/>
        <Property name="ColorTransferFunction"/>
        <Property name="ChannelColors"/>
      </PropertyGroup>
      <PropertyGroup label="Camera">
        <Property name="AutomaticCamera"/>
        <Property name="Position"/>
        <Property name="FocalPoint"/>
        <Property name="ViewUp"/>
        <Property name="ViewAngle"/>
        <Property name="ParallelProjection"/>
        <Property name="ParallelScale"/>
      </PropertyGroup>
      <PropertyGroup label="Shading (Phong, eq. 1)">
        <Property name="Shade"/>
        <Property name="AmbientLightIntensity"/>
        <Property name="Ambient"/>
        <Property name="Diffuse"/>
        <Property name="Specular"/>
        <Property name="SpecularPower"/>
        <Property name="TwoSidedLighting"/>
        <Property name="Lights"/>
      </PropertyGroup>
      <PropertyGroup label="Hanning filter (eq. 14-16)">
        <Property name="NeighbourhoodSize"/>
        <Property name="ActivityRadius"/>
        <Property name="FilterUnits"/>
        <Property name="FilterInterpolation"/>
        <Property name="FilterMethod"/>
        <Property name="FastAngularTolerance"/>
        <Property name="FilteredVolumeMemoryLimit"/>
      </PropertyGroup>
      <PropertyGroup label="Output and speed" panel_visibility="advanced">
        <Property name="ComputeDepth"/>
        <Property name="TerminationTolerance"/>
        <Property name="EarlyRayTermination"/>
        <Property name="EmptySpaceSkipping"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Confocal"/>
        <!-- Shown as the picture (Confocal Picture), not as a colour-mapped slice. -->
        <RepresentationType view="RenderView" type="Confocal Picture"/>
      </Hints>
    </SourceProxy>

    <!-- Channels to an RGB picture (vtkConfocalPseudocolorFilter). -->
    <SourceProxy name="ConfocalPseudocolor" class="vtkConfocalPseudocolorFilter"
                 label="Confocal Pseudocolor">
      <Documentation
          long_help="Mixes the channels of an image or volume into one RGB array, each channel windowed and coloured."
          short_help="Channels to RGB in pseudocolour (nucleus red, other structures green).">
        For every point, each visible channel's value is mapped through its window to 0..1,
        multiplied by its colour, and the colours are added (clamped to 1). The output has the
        input's geometry and one point array "RGB" (float, 3 components): show it with Map
        Scalars off. Windows are automatic by default (the LowPercentile-th to the
        HighPercentile-th percentile of each channel). Works on stacks, projections and the
        renderer's output ("Intensity").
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
        <Documentation>Image data with point scalars, one component per channel.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="ChannelColors" command="SetChannelColor"
                            clean_command="RemoveAllChannelColors" repeat_command="1"
                            use_index="1" number_of_elements_per_command="3"
                            number_of_elements="0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>
          RGB (0 to 1) of channels 0, 1, ..., three numbers per channel; the others use the
          stack's colours (an ImageJ LUT, a palette, an LSM or OME colour), else the defaults
          (grey; red, green; red, green, blue).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ChannelVisibility" command="SetChannelVisibility"
                         repeat_command="1" use_index="1" number_of_elements_per_command="1"
                         number_of_elements="0">
        <Documentation>
          1 (shown) or 0 (hidden) for channels 0, 1, ...; channels not listed are shown.
          Entries are not removed by shortening the list: set 1 to show a channel again.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutoWindow" command="SetAutoWindow" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          On: each channel's window is from its LowPercentile-th to its HighPercentile-th
          percentile. Off: ChannelWindows (channels without one use their min to max).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LowPercentile" command="SetLowPercentile"
                            number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="AutoWindow" value="1"/>
        </Hints>
        <Documentation>Automatic window: the percentile mapped to black (0 to 100).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HighPercentile" command="SetHighPercentile"
                            number_of_elements="1" default_values="99.9">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="AutoWindow" value="1"/>
        </Hints>
        <Documentation>Automatic window: the percentile mapped to full colour (0 to 100).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ChannelWindows" command="SetChannelWindow"
                            clean_command="RemoveAllChannelWindows" repeat_command="1"
                            use_index="1" number_of_elements_per_command="2"
                            number_of_elements="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="AutoWindow" value="0"/>
        </Hints>
        <Documentation>
          With AutoWindow off: low and high (data units) of channels 0, 1, ..., two numbers per
          channel.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Confocal"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="writers">
    <!-- vtkConfocalStackWriter: File > Save Data as an ImageJ hyperstack. -->
    <WriterProxy name="ConfocalStackWriter" class="vtkConfocalStackWriter"
                 label="Confocal Stack Writer">
      <Documentation
          long_help="Writes image data as an ImageJ hyperstack TIFF with its voxel size and channels."
          short_help="ImageJ hyperstack TIFF (opens in ImageJ and the Confocal Stack Reader).">
        One grey page per channel and slice (ImageJ's order), uint8, uint16 or float32 as the
        data, the voxel size in micrometres in ImageJ's description and resolution tags. The
        file is written under a temporary name and renamed when complete.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>A stack (point scalars of type uint8, uint16 or float32).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The TIFF file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FileLowerLeft" command="SetFileLowerLeft" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Off (default): the top row (j = ny - 1) is written first, as the reader expects. On:
          row j = 0 first.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="tif tiff" file_description="Confocal stack (ImageJ hyperstack)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
