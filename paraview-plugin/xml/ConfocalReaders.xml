<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="ConfocalStackReader" class="vtkConfocalStackReader"
                 label="Confocal Stack Reader">
      <Documentation
          long_help="Reads a confocal z-stack: multi-page TIFF, ImageJ hyperstack, OME-TIFF, Zeiss LSM or a series of single-page TIFF files."
          short_help="Confocal z-stack (TIFF, ImageJ, OME-TIFF, Zeiss LSM) with its voxel size, channels and time points.">
        Reads a confocal-microscope z-stack into image data. Channels become the components of
        one point array "Intensity" (names from OME-XML, LSM or ImageJ labels, else
        red/green/blue or "channel N"; colours, where the file has them, in field data
        "ChannelColors"); the spacing is the voxel size in micrometres from OME
        PhysicalSizeX/Y/Z, LSM CZ_LSMINFO, the ImageJ description (unit, spacing,
        1/XResolution) or the TIFF resolution tags, in that order (field data "SpacingUnit" is
        "um", or "pixel" for an uncalibrated file). Palette (LUT) stacks read as their stored
        values; LSM thumbnails are skipped. The time points of a time series are ParaView's
        time steps (in seconds when the file gives the interval, else numbered): the time
        controls step through them. Only the slices ParaView asks for are read. Several files
        given as FileName form a series (natural order, every page a slice); with no FileName,
        FilePattern and FileRange name the series.
      </Documentation>
      <StringVectorProperty name="FileName" command="AddFileName"
                            clean_command="RemoveAllFileNames" animateable="0"
                            number_of_elements="1" repeat_command="1"
                            number_of_elements_per_command="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>
          The file to read (a multi-page TIFF, ImageJ hyperstack or OME-TIFF), or several
          single-page files that form a series: they are sorted in natural order (slice2 before
          slice10) and must be numbered without gaps. Takes precedence over FilePattern.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FilePattern" command="SetFilePattern" animateable="0"
                            number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>
          A numbered series as a printf-style pattern with one integer conversion, e.g.
          /data/cell/slice_%03d.tif, expanded for every number of FileRange. Used only when
          FileName is empty. Every file of the range must exist.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FileRange" command="SetFileRange" number_of_elements="2"
                         default_values="0 0" panel_visibility="advanced">
        <Documentation>First and last number (inclusive) substituted into FilePattern.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ChannelRangeInfo" command="GetChannelRange" information_only="1"
                         number_of_elements="2" default_values="-1 -1">
        <SimpleIntInformationHelper/>
      </IntVectorProperty>
      <IntVectorProperty name="Channel" command="SetChannel" number_of_elements="1"
                         default_values="-1">
        <IntRangeDomain name="range" default_mode="min">
          <RequiredProperties>
            <Property name="ChannelRangeInfo" function="Range"/>
          </RequiredProperties>
        </IntRangeDomain>
        <Documentation>
          The channel to read (0-based), or -1 for all channels as components of "Intensity".
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TimePointRangeInfo" command="GetTimePointRange"
                         information_only="1" number_of_elements="2" default_values="0 0">
        <SimpleIntInformationHelper/>
        <Documentation>The first and last time point (0 and time points - 1).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>
          The times of the time points (seconds from the first when the file gives the
          interval: OME TimeIncrement, LSM TimeIntervall, ImageJ finterval; else 0, 1, 2, ...).
          ParaView's time controls select the time point to read; a stack of one time point has
          none.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OverrideSpacing" command="SetOverrideSpacing"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Use DataSpacing instead of the voxel size stored in the file.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DataSpacing" command="SetDataSpacing" number_of_elements="3"
                            default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="OverrideSpacing" value="1"/>
        </Hints>
        <Documentation>
          Voxel size in micrometres (x, y, z) used when OverrideSpacing is on.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FileLowerLeft" command="SetFileLowerLeft" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Off (default): rows are flipped so that the image is upright as in ImageJ. On: the
          file's first row is the image's row j = 0.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ChannelNames" command="GetChannelNames" information_only="1">
        <StringArrayHelper/>
        <Documentation>The names of the file's channels.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ChannelValueRanges" command="GetChannelValueRanges"
                            information_only="1">
        <StringArrayHelper/>
        <Documentation>
          For each channel read, "min .. max" of its finite values, or "no finite values" (a
          float channel of NaN and infinities, whose range VTK cannot give).
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SpacingUnit" command="GetSpacingUnit" information_only="1"
                            number_of_elements="1" default_values="">
        <SimpleStringInformationHelper/>
        <Documentation>"um" for a calibrated stack (or OverrideSpacing), "pixel" otherwise.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="StackKind" command="GetStackKind" information_only="1"
                            number_of_elements="1" default_values="">
        <SimpleStringInformationHelper/>
        <Documentation>What the file is: "OME-TIFF", "LSM", "ImageJ hyperstack", "TIFF", ...</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SpacingSource" command="GetSpacingSource"
                            information_only="1" number_of_elements="1" default_values="">
        <SimpleStringInformationHelper/>
        <Documentation>
          Where the voxel size came from: "OME-XML", "LSM", "ImageJ", "TIFF resolution tags", ...
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="tif tiff ome.tif ome.tiff lsm"
                       file_description="Confocal stack (TIFF, ImageJ, OME-TIFF, Zeiss LSM)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
