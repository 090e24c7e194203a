<ServerManagerConfiguration>
  <!-- The demo scene of the ScanlineVolume project as a ParaView source. -->
  <ProxyGroup name="sources">
    <SourceProxy name="ScanlineOverlapSource"
                 class="vtkScanlineOverlapSource"
                 label="Scan-line Overlap Demo">
      <Documentation
        short_help="Intersecting curvilinear grids of one analytic field."
        long_help="The demo scene of the Scan-line Volume plugin: structured grids that intersect without sharing faces.">
        Produces a multiblock dataset of vtkStructuredGrid blocks ("grid 0",
        "grid 1", ...) that together cover the box [-1,1]^3. Every block has the
        float point array "Field" (an analytic field in about [-0.1, 1.2]) and
        the cell array "CellField". In mode Overlap, three grids intersect
        without sharing faces; in mode Single, one grid covers the same box
        with the same field. Show it with the "Scan-line Volume"
        representation, coloured by Field.
      </Documentation>
      <IntVectorProperty name="Mode"
                         command="SetMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Overlap" />
          <Entry value="1" text="Single" />
        </EnumerationDomain>
        <Documentation>
          Overlap (0, default): three intersecting curvilinear grids. Single
          (1): one grid covering the same box with the same field.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Resolution"
                         command="SetResolution"
                         number_of_elements="1"
                         default_values="17">
        <IntRangeDomain name="range" min="2" max="257" />
        <Documentation>
          Points along each edge of every grid (a grid has Resolution^3
          points). Default 17, range 2..257; values outside are clamped.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EmbeddedSurface"
                         command="SetEmbeddedSurface"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Add a last block "surface": a translucent sphere (polydata with
          normals and RGBA colours) that Scan-line Volume draws as an
          embedded surface. Default off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BlockPieces"
                         command="SetBlockPiece"
                         set_number_command="SetNumberOfBlockPieces"
                         repeat_command="1"
                         use_index="1"
                         number_of_elements_per_command="1"
                         number_of_elements="0"
                         panel_visibility="advanced">
        <Documentation>
          In a parallel run (pvbatch or pvserver on MPI), the process that
          generates each block: entry b is block b's process (modulo the
          number of processes; -1: round robin). Empty (the default): block
          b on process b modulo the number of processes. The other
          processes keep the block's place and name with no data.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Scan-line Volume" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="ScanlineShuttleSource"
                 class="vtkScanlineShuttleSource"
                 label="Scan-line Synthetic Shuttle">
      <Documentation
        short_help="The thesis's 9-grid shuttle dimensions, as intersecting synthetic grids."
        long_help="Nine intersecting structured grids with the dimensions of Tarantino's Table 4.1 and an analytic Density field.">
        Produces a multiblock dataset of nine vtkStructuredGrid blocks
        ("grid 1" to "grid 9") with the dimensions of the thesis's Table 4.1
        (941,159 points at Scale 1) and the float point array "Density".
        The grids intersect: a test and benchmark scene for Scan-line Volume.
      </Documentation>
      <DoubleVectorProperty name="Scale"
                            command="SetScale"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0.1" max="4.0" />
        <Documentation>
          Factor on every grid dimension (each rounded, at least 2). Default
          1 (the thesis's dimensions), range 0.1..4; clamped.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BlockPieces"
                         command="SetBlockPiece"
                         set_number_command="SetNumberOfBlockPieces"
                         repeat_command="1"
                         use_index="1"
                         number_of_elements_per_command="1"
                         number_of_elements="0"
                         panel_visibility="advanced">
        <Documentation>
          In a parallel run (pvbatch or pvserver on MPI), the process that
          generates each block: entry b is block b's process (modulo the
          number of processes; -1: round robin). Empty (the default): block
          b on process b modulo the number of processes. The other
          processes keep the block's place and name with no data.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Scan-line Volume" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
