<ServerManagerConfiguration>
  <!--
    The "Scan-line Volume" representation (vtkScanlineVolumeRepresentation).
    The extensions that offer it for every dataset type the mapper renders are
    made from ScanlineVolumeExtension.xml.in (Plugin/CMakeLists.txt).
  -->
  <ProxyGroup name="representations">
    <RepresentationProxy name="ScanlineVolumeRepresentation"
                         class="vtkScanlineVolumeRepresentation"
                         processes="client|renderserver|dataserver">
      <Documentation
        short_help="Scan-line direct volume rendering of intersecting grids."
        long_help="CPU scan-line volume rendering of multiblock, partitioned and single structured or unstructured grids whose blocks may intersect.">
        Renders the input with vtkScanlineVolumeMapper (Tarantino 1996): cell
        faces are scan converted and every ray tracks, grid by grid, whether
        it is inside; where grids overlap their values are combined by
        OverlapPolicy. Blocks may be vtkStructuredGrid, vtkUnstructuredGrid
        (tetrahedra, hexahedra, wedges, pyramids, voxels), vtkImageData or
        vtkRectilinearGrid. Colour with a point or cell array and ParaView's
        colour map and opacity editors (component 0 of multi-component
        arrays). Translation, Scale, Orientation, Origin and User Transform
        place the volume as for ParaView's other representations.
        UseRestrictBox renders only an axis-aligned box of the data;
        PreviewDepth and InteractivePreviewDepth draw the fast k-d tree
        preview. The preview, and the culling of cells outside the restrict
        box or the view, need the Scan-line K-d Tree filter directly
        upstream.
      </Documentation>
      <InputProperty command="SetInputConnection"
                     name="Input">
        <DataTypeDomain composite_data_supported="1"
                        name="input_type">
          <DataType value="vtkDataSet" />
          <DataType value="vtkDataObjectTree" child_match="any">
            <DataType value="vtkDataSet" />
          </DataType>
        </DataTypeDomain>
        <InputArrayDomain name="input_array_any" />
        <Documentation>Set the input to the representation.</Documentation>
      </InputProperty>
      <IntVectorProperty command="SetVisibility"
                         default_values="1"
                         name="Visibility"
                         number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Set the visibility for this
        representation.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetForceUseCache"
                         default_values="0"
                         is_internal="1"
                         name="ForceUseCache"
                         number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Cache the delivered data whatever the view says (used
        by comparative views).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetForcedCacheKey"
                            default_values="none"
                            is_internal="1"
                            name="ForcedCacheKey"
                            number_of_elements="1">
        <DoubleRangeDomain name="range" />
        <Documentation>Cache key used when ForceUseCache is on.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty command="SetInputArrayToProcess"
                            element_types="0 0 0 0 2"
                            name="ColorArrayName"
                            no_custom_default="1"
                            number_of_elements="5">
        <Documentation>
          The point or cell array to volume render (component 0). An array
          that no block has gives an error naming the arrays there are, and
          nothing is drawn; with no array (solid colour) nothing is drawn.
        </Documentation>
        <RepresentedArrayListDomain name="array_list"
                                    input_domain_name="input_array_any">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </RepresentedArrayListDomain>
      </StringVectorProperty>
      <ProxyProperty command="SetLookupTable"
                     name="LookupTable">
        <ProxyGroupDomain name="groups">
          <Group name="lookup_tables" />
        </ProxyGroupDomain>
        <Documentation>The colour transfer function (PVLookupTable) mapping
        the array to colour.</Documentation>
      </ProxyProperty>
      <ProxyProperty command="SetScalarOpacity"
                     name="ScalarOpacityFunction">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions" />
        </ProxyGroupDomain>
        <Documentation>The opacity transfer function mapping the array to
        opacity per ScalarOpacityUnitDistance.</Documentation>
      </ProxyProperty>
      <DoubleVectorProperty command="SetScalarOpacityUnitDistance"
                            default_values="1"
                            name="ScalarOpacityUnitDistance"
                            number_of_elements="1">
        <BoundsDomain mode="approximate_cell_length"
                      name="bounds">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>
          The distance over which a segment reaches the opacity of the
          opacity transfer function. Default: about the length of a cell of
          the input (1 without input); must be positive.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetOverlapPolicy"
                         default_values="0"
                         name="OverlapPolicy"
                         number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Average" value="0" />
          <Entry text="Priority" value="1" />
          <Entry text="Sum" value="2" />
        </EnumerationDomain>
        <Documentation>
          How the values of overlapping grids combine. Average (0, default):
          the mean of the covering grids' own interpolated fields. Priority
          (1): the covering grid chosen by PriorityRule wins. Sum (2): the
          grids are separate media whose extinction and emission add.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetPriorityRule"
                         default_values="0"
                         name="PriorityRule"
                         number_of_elements="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="Finest Cell" value="0" />
          <Entry text="Block Order" value="1" />
        </EnumerationDomain>
        <Documentation>
          Under OverlapPolicy Priority: Finest Cell (0, default), the grid
          whose local cell is smallest wins; Block Order (1), the first block
          wins. Advanced.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetEarlyTerminationOpacity"
                            default_values="0.99"
                            name="EarlyTerminationOpacity"
                            number_of_elements="1">
        <DoubleRangeDomain min="0" max="1" name="range" />
        <Documentation>
          A ray stops compositing once its opacity reaches this value. Default
          0.99, range 0..1 (values outside are clamped); 1 composites every
          segment.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetNumberOfThreads"
                         default_values="0"
                         name="NumberOfThreads"
                         number_of_elements="1">
        <IntRangeDomain min="0" max="1024" name="range" />
        <Documentation>
          Threads that share the queue of scan-line bands (OpenMP). Default 0:
          all available; range 0..1024 (clamped). The image is bitwise
          identical for any value.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetIntegrationMethod"
                         default_values="1"
                         name="IntegrationMethod"
                         number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Homogeneous" value="0" />
          <Entry text="Pre-integrated" value="1" />
          <Entry text="Subdivided" value="2" />
        </EnumerationDomain>
        <Documentation>
          How each depth interval between two face crossings is integrated.
          Homogeneous (0): the mean of its end values through the transfer
          function, integrated exponentially (Tarantino 3.1.6), the cheapest.
          Pre-integrated (1, default): exact for the scalar varying linearly
          along the interval, up to the error of the pre-integration table;
          under OverlapPolicy Sum it falls back to Subdivided. Subdivided (2):
          Subdivisions homogeneous sub-steps. The default was chosen from the
          accuracy-against-time report (Testing/Benchmarks/AccuracyVsTime.md):
          about 3x closer to the ground truth for about 1.9x the time.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetBlendMode"
                         default_values="0"
                         name="BlendMode"
                         number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Composite" value="0" />
          <Entry text="Maximum Intensity" value="1" />
          <Entry text="Minimum Intensity" value="2" />
          <Entry text="Average Intensity" value="3" />
          <Entry text="Additive" value="4" />
        </EnumerationDomain>
        <Documentation>
          How samples along a ray combine. Composite (0, default): emission
          and absorption, front to back. Maximum / Minimum Intensity (1, 2):
          the extremum of every covering grid's field along the ray, through
          the transfer function (no depth sort needed). Average Intensity (3)
          and Additive (4): grey, the mean and the integral per scalar
          opacity unit distance of the scalar times its opacity.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetShade"
                         default_values="0"
                         name="Shade"
                         number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Gradient Phong shading of the volume against the view's lights
          (vtkVolumeProperty Shade), with Ambient, Diffuse, Specular and
          SpecularPower. Shared with ParaView's Volume representation of the
          same data where there is one.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetAmbient"
                            default_values="0"
                            name="Ambient"
                            number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>Ambient coefficient: volume shading and embedded surfaces (shared with the Surface representation's Lighting).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetDiffuse"
                            default_values="1"
                            name="Diffuse"
                            number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>Diffuse coefficient: volume shading and embedded surfaces.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSpecular"
                            default_values="0"
                            name="Specular"
                            number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>Specular coefficient: volume shading and embedded surfaces.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSpecularPower"
                            default_values="100"
                            name="SpecularPower"
                            number_of_elements="1">
        <DoubleRangeDomain max="100" min="0" name="range" />
        <Documentation>Specular exponent: volume shading and embedded surfaces.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSpecularColor"
                            default_values="1 1 1"
                            name="SpecularColor"
                            number_of_elements="3">
        <DoubleRangeDomain max="1 1 1" min="0 0 0" name="range" />
        <Documentation>Specular colour of embedded surfaces (polydata blocks).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetDiffuseColor"
                            default_values="1 1 1"
                            name="DiffuseColor"
                            number_of_elements="3">
        <DoubleRangeDomain max="1 1 1" min="0 0 0" name="range" />
        <Documentation>
          Colour of embedded surfaces (polydata blocks) without unsigned char
          RGB(A) colour scalars: the Surface representation's Solid Color.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetOpacity"
                            default_values="1"
                            name="Opacity"
                            number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>
          Opacity of embedded surfaces (polydata blocks): translucent ones
          are composited in depth order among the volume segments, opaque
          ones end the rays, fully transparent ones change nothing.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetSubdivisions"
                         default_values="8"
                         name="Subdivisions"
                         number_of_elements="1"
                         panel_visibility="advanced">
        <IntRangeDomain min="1" max="1024" name="range" />
        <Documentation>
          Sub-steps per interval with IntegrationMethod Subdivided. Default 8,
          range 1..1024 (clamped). Advanced.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetPreIntegrationTableSize"
                         default_values="256"
                         name="PreIntegrationTableSize"
                         number_of_elements="1"
                         panel_visibility="advanced">
        <IntRangeDomain min="16" max="1024" name="range" />
        <Documentation>
          Side of the pre-integration table. Default 256 (256 KiB, largest
          lookup error 4.7e-4), range 16..1024 (clamped); the table is built
          once per size and process. Advanced.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetQuadSplit"
                         default_values="2"
                         name="QuadSplit"
                         number_of_elements="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="2 triangles" value="2" />
          <Entry text="4 triangles" value="4" />
        </EnumerationDomain>
        <Documentation>
          Triangles per quadrilateral cell face: 2 (default; split on the
          diagonal through its lowest-ID point, as in Tarantino's thesis) or 4
          (around a centre point carrying the mean of the corners, so the
          image does not depend on the diagonal). A Scan-line K-d Tree
          upstream must use the same value. Advanced.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="GetQuadSplit"
                         information_only="1"
                         name="QuadSplitInfo">
        <SimpleIntInformationHelper />
        <Documentation>The QuadSplit in effect.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="GetBlendMode"
                         information_only="1"
                         name="BlendModeInfo">
        <SimpleIntInformationHelper />
        <Documentation>The BlendMode in effect (after clamping).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="GetIntegrationMethod"
                         information_only="1"
                         name="IntegrationMethodInfo">
        <SimpleIntInformationHelper />
        <Documentation>The IntegrationMethod in effect (after clamping).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetImageSampleDistance"
                            default_values="1"
                            name="ImageSampleDistance"
                            number_of_elements="1">
        <DoubleRangeDomain min="1" max="32" name="range" />
        <Documentation>
          Still renders are computed at 1/ImageSampleDistance of the view's
          resolution in each direction and upsampled. Default 1, range 1..32
          (values outside are clamped).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetInteractiveImageSampleDistance"
                            default_values="4"
                            name="InteractiveImageSampleDistance"
                            number_of_elements="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain min="1" max="32" name="range" />
        <Documentation>
          Image sample distance while the camera moves: interactive renders,
          and renders where ParaView uses LOD (its LOD threshold), use the
          larger of this and ImageSampleDistance; the next still render goes
          back to ImageSampleDistance. Default 4, range 1..32 (values outside
          are clamped); 1 keeps full resolution. Not applied while
          InteractivePreviewDepth draws the k-d tree preview. Advanced.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetUseRestrictBox"
                         default_values="0"
                         name="UseRestrictBox"
                         number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Render only the axis-aligned restrict box [RestrictBoxPosition,
          RestrictBoxPosition + RestrictBoxScale] (thesis 3.1.5): rays are
          composited inside it only, partial cells at its faces included.
          Default 0 (off). With the Scan-line K-d Tree filter upstream, the
          cells outside the box are culled before scan conversion.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetRestrictBoxPosition"
                            default_values="0 0 0"
                            name="RestrictBoxPosition"
                            number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>
          One corner of the restrict box (data coordinates). Default 0 0 0;
          components are clamped to -1e30..1e30, NaN is refused with an
          error.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetRestrictBoxScale"
                            default_values="1 1 1"
                            name="RestrictBoxScale"
                            number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>
          The restrict box's extent along x, y and z from RestrictBoxPosition:
          the box is [Position, Position + Scale] per axis, from the smaller
          to the larger end (a negative scale extends below the position).
          Default 1 1 1; components are clamped to -1e30..1e30, NaN is
          refused with an error.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetPosition"
                            default_values="0 0 0"
                            label="Translation"
                            name="Position"
                            number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>The volume's translation (vtkProp3D position).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetScale"
                            default_values="1 1 1"
                            name="Scale"
                            number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>The volume's scale along x, y and z; opacities stay per world unit distance.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetOrientation"
                            default_values="0 0 0"
                            name="Orientation"
                            number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>The volume's orientation: rotations in degrees about x, y and z.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetOrigin"
                            default_values="0 0 0"
                            name="Origin"
                            number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>The point the volume is scaled and rotated about.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty argument_is_array="1"
                            command="SetUserTransform"
                            default_values="1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"
                            name="UserTransform"
                            number_of_elements="16">
        <Documentation>A 4x4 matrix (row-major) applied after the others; it must be an invertible affine map, else nothing is drawn, with an error.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetUseKdTree"
                         default_values="1"
                         name="UseKdTree"
                         number_of_elements="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Use the k-d tree that the Scan-line K-d Tree filter attached to the
          input (if any) for culling and previews. Default 1; culling never
          changes the image. Advanced.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetPreviewDepth"
                         default_values="-1"
                         name="PreviewDepth"
                         number_of_elements="1">
        <IntRangeDomain min="-1" max="64" name="range" />
        <Documentation>
          -1 (default): render the cells exactly. 0..64: draw the k-d tree's
          approximation at this depth instead (thesis 3.4.3): the tree's
          nodes at this depth (or leaves above it) inside the restrict box,
          each a box with trilinear corner values; deeper is closer to the
          exact image. Needs the Scan-line K-d Tree filter upstream (else the
          exact image is drawn, with a warning). Values outside are clamped.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetPreviewTolerance"
                            default_values="0"
                            name="PreviewTolerance"
                            number_of_elements="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>
          With a preview (PreviewDepth or InteractivePreviewDepth >= 0), a
          node whose error term (the largest deviation of the data from its
          approximation, in units of the array) is at most this is drawn
          whole rather than refined. Default 0 (the depth alone decides),
          range 0..1e30 (clamped); NaN is refused with an error. Advanced.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetInteractivePreviewDepth"
                         default_values="-1"
                         name="InteractivePreviewDepth"
                         number_of_elements="1"
                         panel_visibility="advanced">
        <IntRangeDomain min="-1" max="64" name="range" />
        <Documentation>
          The level of detail while the camera moves. -1 (default): the
          coarser InteractiveImageSampleDistance. 0..64: interactive renders
          draw the k-d tree preview at this depth, at ImageSampleDistance,
          instead (InteractiveImageSampleDistance is then not applied); the
          next still render goes back to PreviewDepth and
          ImageSampleDistance. Needs the Scan-line K-d Tree filter upstream;
          without a tree in use interactive renders keep the coarser sample
          distance. Values outside are clamped. Advanced.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="GetImageSampleDistance"
                            information_only="1"
                            name="ImageSampleDistanceInfo">
        <SimpleDoubleInformationHelper />
        <Documentation>The ImageSampleDistance in effect (after
        clamping).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="GetPreviewTolerance"
                            information_only="1"
                            name="PreviewToleranceInfo">
        <SimpleDoubleInformationHelper />
        <Documentation>The PreviewTolerance in effect (after
        clamping).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="GetRestrictBoxPosition"
                            information_only="1"
                            name="RestrictBoxPositionInfo">
        <SimpleDoubleInformationHelper />
        <Documentation>The RestrictBoxPosition in effect (after
        clamping).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="GetRestrictBoxScale"
                            information_only="1"
                            name="RestrictBoxScaleInfo">
        <SimpleDoubleInformationHelper />
        <Documentation>The RestrictBoxScale in effect (after
        clamping).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="GetLastRenderImageSampleDistance"
                            information_only="1"
                            name="LastRenderImageSampleDistance">
        <SimpleDoubleInformationHelper />
        <Documentation>The image sample distance of the last render (0 before
        the first).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="GetLastRenderInteractive"
                         information_only="1"
                         name="LastRenderInteractive">
        <SimpleIntInformationHelper />
        <Documentation>1 if the last render was interactive (LOD or
        interactive frame rate), else 0.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="GetLastRenderSuspendedDepthPeelingForVolumes"
                         information_only="1"
                         name="LastRenderSuspendedDepthPeelingForVolumes">
        <SimpleIntInformationHelper />
        <Documentation>1 if this representation switched the view's depth
        peeling for volumes off during its last render (it is switched back
        after every render).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="GetLastRenderPreviewDepth"
                         information_only="1"
                         name="LastRenderPreviewDepth">
        <SimpleIntInformationHelper />
        <Documentation>The preview depth given to the mapper for the last
        render (-1: exact; InteractivePreviewDepth during interactive renders
        with a tree in use).</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty command="GetLastRenderCulledTriangleCount"
                            information_only="1"
                            name="LastRenderCulledTriangleCount">
        <SimpleIdTypeInformationHelper />
        <Documentation>Triangles the k-d tree culled (outside the restrict
        box or the view) in the last render; 0 without a tree.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty command="GetLastRenderPreviewBoxCount"
                            information_only="1"
                            name="LastRenderPreviewBoxCount">
        <SimpleIdTypeInformationHelper />
        <Documentation>Boxes drawn by the k-d tree preview in the last render;
        0 for an exact render.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty command="GetLastRenderPreviewError"
                            information_only="1"
                            name="LastRenderPreviewError">
        <SimpleDoubleInformationHelper />
        <Documentation>The largest error term of the boxes the last preview
        drew (how far the data deviate from what is drawn); 0 for an exact
        render.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="GetLastRenderKdTreeInUse"
                         information_only="1"
                         name="LastRenderKdTreeInUse">
        <SimpleIntInformationHelper />
        <Documentation>1 if the last render used a k-d tree attached by the
        Scan-line K-d Tree filter, else 0.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty command="GetLastRenderProcesses"
                            information_only="1"
                            name="LastRenderProcesses">
        <SimpleIdTypeInformationHelper />
        <Documentation>Processes the last render ran on: 1 in serial, the MPI processes in parallel (sort-first; see the mapper).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty command="GetLastRenderNumberOfGrids"
                            information_only="1"
                            name="LastRenderNumberOfGrids">
        <SimpleIdTypeInformationHelper />
        <Documentation>Grids (blocks) this process held in the last render.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty command="GetLastRenderFragmentCount"
                            information_only="1"
                            name="LastRenderFragmentCount">
        <SimpleIdTypeInformationHelper />
        <Documentation>Pixel-face crossings of the last render, the whole image's (summed over the processes in parallel).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty command="GetLastRenderBytesSent"
                            information_only="1"
                            name="LastRenderBytesSent">
        <SimpleIdTypeInformationHelper />
        <Documentation>Parallel: bytes of screen-space triangles this process sent the other processes in the last render (0 in serial).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty command="GetLastRenderBytesReceived"
                            information_only="1"
                            name="LastRenderBytesReceived">
        <SimpleIdTypeInformationHelper />
        <Documentation>Parallel: bytes of triangles this process received from the others in the last render (0 in serial).</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty command="GetLastRenderDistributeTime"
                            information_only="1"
                            name="LastRenderDistributeTime">
        <SimpleDoubleInformationHelper />
        <Documentation>Parallel: seconds this process spent transforming, culling and packing its triangles in the last render.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="GetLastRenderExchangeTime"
                            information_only="1"
                            name="LastRenderExchangeTime">
        <SimpleDoubleInformationHelper />
        <Documentation>Parallel: seconds of the triangle exchange in the last render.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="GetLastRenderGatherTime"
                            information_only="1"
                            name="LastRenderGatherTime">
        <SimpleDoubleInformationHelper />
        <Documentation>Parallel: seconds gathering the rows on process 0 in the last render.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="GetLastRenderScanTime"
                            information_only="1"
                            name="LastRenderScanTime">
        <SimpleDoubleInformationHelper />
        <Documentation>Seconds of scan conversion and compositing of this process's rows in the last render.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty command="GetLastRenderTrianglesReused"
                            information_only="1"
                            name="LastRenderTrianglesReused">
        <SimpleIdTypeInformationHelper />
        <Documentation>Parallel: 1 when the last render exchanged no triangles, nothing they depend on (camera, data, array, culling, shading, surface lighting) having changed on any process, e.g. after a transfer function edit; else 0.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty command="GetLastRenderBytesTotal"
                            information_only="1"
                            name="LastRenderBytesTotal">
        <SimpleIdTypeInformationHelper />
        <Documentation>Parallel: bytes of triangles all processes sent in the last render.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty command="GetLastRenderMaxDistributeTime"
                            information_only="1"
                            name="LastRenderMaxDistributeTime">
        <SimpleDoubleInformationHelper />
        <Documentation>Parallel: the largest seconds any process spent preparing its triangles in the last render.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="GetLastRenderMaxExchangeTime"
                            information_only="1"
                            name="LastRenderMaxExchangeTime">
        <SimpleDoubleInformationHelper />
        <Documentation>Parallel: the largest seconds any process spent in the triangle exchange in the last render.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="GetLastRenderMaxScanTime"
                            information_only="1"
                            name="LastRenderMaxScanTime">
        <SimpleDoubleInformationHelper />
        <Documentation>Parallel: the largest seconds any process spent scanning its rows in the last render.</Documentation>
      </DoubleVectorProperty>
      <!-- End of ScanlineVolumeRepresentation -->
    </RepresentationProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
