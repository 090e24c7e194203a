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
      <Hints>
        <ShowInMenu category="Scan-line Volume" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
