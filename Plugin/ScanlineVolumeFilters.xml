<ServerManagerConfiguration>
  <!-- The filters of the ScanlineVolume project. -->
  <ProxyGroup name="filters">
    <SourceProxy name="ScanlineKdTree"
                 class="vtkScanlineKdTreeFilter"
                 label="Scan-line K-d Tree">
      <Documentation
        short_help="Attach the scan-line k-d tree for restrict-box culling and fast previews."
        long_help="Attaches the k-d tree of the Scan-line Volume representation (Tarantino 1996, 3.4) to a dataset: culling of cells outside the restrict box or the view, and fast approximate previews.">
        The output is the input (a shallow copy of the same type: multiblock,
        partitioned collection or single grid) with the k-d tree of its cell
        faces added to the field data as "ScanlineKdTree.*" arrays, together
        with per-node approximations of its numeric point and cell arrays.
        Show the output with the "Scan-line Volume" representation: it skips
        subtrees outside the restrict box (UseRestrictBox) or the view before
        scan conversion (the image does not change), and PreviewDepth and
        InteractivePreviewDepth draw the tree's approximation instead of the
        cells. The tree depends on the geometry only: camera changes,
        transfer function edits and array choices never re-execute this
        filter. Apply it directly upstream of the representation; a filter in
        between that changes the geometry makes the representation ignore
        the tree (with a warning), never draw wrongly.
      </Documentation>
      <InputProperty command="SetInputConnection"
                     name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain composite_data_supported="1"
                        name="input_type">
          <DataType value="vtkDataSet" />
          <DataType value="vtkDataObjectTree" />
        </DataTypeDomain>
        <Documentation>
          A volume dataset (structured, unstructured, image or rectilinear
          grid), or a multiblock or partitioned collection of them.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="LeafThreshold"
                         command="SetLeafThreshold"
                         number_of_elements="1"
                         default_values="256">
        <IntRangeDomain name="range" min="1" max="10000000" />
        <Documentation>
          A node receiving fewer triangles than this is a leaf. Smaller
          leaves cull finer and let previews go deeper, at the cost of more
          nodes and build time. Default 256, range 1..10000000; values
          outside are clamped.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxDepth"
                         command="SetMaxDepth"
                         number_of_elements="1"
                         default_values="24"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>
          The deepest tree level. Default 24, range 1..64; values outside are
          clamped. Advanced.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="QuadSplit"
                         command="SetQuadSplit"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="2" text="2 triangles" />
          <Entry value="4" text="4 triangles" />
        </EnumerationDomain>
        <Documentation>
          Triangles per quadrilateral face: 2 (default) or 4. It must match the
          Scan-line Volume representation's QuadSplit, or the tree is not used
          (with a warning). Advanced.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LeafThresholdInfo"
                         command="GetLeafThreshold"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>The LeafThreshold in effect (after
        clamping).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxDepthInfo"
                         command="GetMaxDepth"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>The MaxDepth in effect (after clamping).</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="NumberOfNodes"
                            command="GetNumberOfNodes"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>Nodes of the tree built by the last
        execution.</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfTriangles"
                            command="GetNumberOfTriangles"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>Triangles (cell faces) the tree
        indexes.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="TreeDepth"
                         command="GetTreeDepth"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>The deepest level of the tree.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfFields"
                         command="GetNumberOfFields"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>Arrays approximated per node (for
        previews).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BuildTime"
                            command="GetBuildTime"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>Seconds the last execution took to build the
        tree.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Scan-line Volume" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
