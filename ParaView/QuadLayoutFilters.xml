<ServerManagerConfiguration>
  <!-- QuadLayout's source and stage filters. Defaults and ranges are those of the C++ classes
       (Filters/*.h); the proxies follow ParaView's filters_filterscore.xml. -->
  <ProxyGroup name="sources">
    <SourceProxy name="QuadMeshSource" class="vtkQuadMeshSource" label="Quad Mesh Source">
      <Documentation
        long_help="Makes the small quad meshes QuadLayout uses as examples and default input."
        short_help="Example quad meshes.">
        A generated quad mesh with double-precision points: ShellPlate (default; a bent 24 x 12
        shell plate with six staggered rectangular holes in two rows, the quadlayout default
        input; Resolution = quads per unit length), Cube (Resolution x Resolution quads per side), Torus
        (4 Resolution x 2 Resolution quads, no singularity), Grid (Resolution x Resolution) or
        GridWithHole (3 Resolution grid with a Resolution x Resolution hole).
      </Documentation>
      <IntVectorProperty name="Shape" command="SetShape" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="ShellPlate" />
          <Entry value="1" text="Cube" />
          <Entry value="2" text="Torus" />
          <Entry value="3" text="Grid" />
          <Entry value="4" text="GridWithHole" />
        </EnumerationDomain>
        <Documentation>Which mesh to make. Default ShellPlate.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1"
        default_values="2">
        <IntRangeDomain name="range" min="1" max="200" />
        <Documentation>Size parameter of the shape, 1 to 200 (quads per unit length for
          ShellPlate, per side otherwise, as above). Default 2.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="QuadLayout" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="QuadMeshValidator" class="vtkQuadMeshValidator"
      label="Quad Mesh Validator">
      <Documentation
        long_help="Annotates a polygonal surface with everything that keeps it from being a valid quad mesh."
        short_help="Validate a quad mesh.">
        First stage of QuadLayout. Passes the input through with the cell array QuadValidity
        (bitfield per face, 0 when fine: 1 not a quad, 2 point id out of range, 4 repeated
        vertex, 8 degenerate, 16 non-manifold edge, 32 non-manifold vertex, 64 inconsistently
        oriented, 128 non-finite point) and the field data IsValidQuadMesh, NumberOf(Problem)
        counts, ConnectedComponents, FlippedFaces, DroppedPoints and ValidationMessages. Colour
        by QuadValidity to see the faulty faces. Later stages require a valid mesh.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A polygonal surface.</Documentation>
      </InputProperty>
      <IntVectorProperty name="RepairOrientation" command="SetRepairOrientation"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Flip faces so that every orientable component is consistently
          oriented (the lowest face id of each component keeps its orientation; FlippedFaces
          counts them). Default off: inconsistent orientation is reported as an
          error.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DropUnusedPoints" command="SetDropUnusedPoints"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Remove points no face uses (point array OriginalPointId records the
          input id; DroppedPoints counts them). Default off: unused points are kept.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RejectDegenerateFaces" command="SetRejectDegenerateFaces"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Treat zero-area faces as errors. Default off: they are counted and
          reported but the mesh stays valid.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumMessagesPerKind" command="SetMaximumMessagesPerKind"
        number_of_elements="1" default_values="100" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Maximum number of ValidationMessages per problem kind, 1 or more (the
          counts stay exact). Default 100.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0" />
      <Hints>
        <ShowInMenu category="QuadLayout" />
        <Visibility replace_input="1" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="FeatureCurveExtractor" class="vtkFeatureCurveExtractor" label="Feature Curve Extractor">
      <Documentation
        long_help="Finds the sharp feature edges of a quad mesh and chains them into feature curves."
        short_help="Sharp feature curves.">
        Sharp features (DESIGN section 8): interior edges whose faces' normals differ by more
        than FeatureAngle, or given by the user, chained into curves between corners (dangling
        ends, junctions, ends on the boundary, turns). Output: one polyline per curve
        (FeatureCurveId, IsClosed, Length) and one vertex per corner (FeatureCurveId -1), on the
        input's points (point array IsFeatureCorner); field data NumberOfFeatureEdges,
        NumberOfFeatureCurves, NumberOfFeatureCorners.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A valid quad mesh (see Quad Mesh Validator); line cells with a nonzero
          cell array FeatureEdge are feature edges given by the user.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1"
        default_values="35">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>Dihedral angle in degrees, 0 to 180, above which an interior edge is a
          feature edge; 0 turns the test off. Default 35.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CornerAngle" command="SetCornerAngle" number_of_elements="1"
        default_values="35" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>Turn angle in degrees, 0 to 180, above which a curve vertex is a corner
          (0: only combinatorial corners). Default 35.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="QuadLayout" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="FeatureCut" class="vtkFeatureCut" label="Feature Cut">
      <Documentation
        long_help="Cuts a quad mesh open along its sharp feature curves so that the layout respects them."
        short_help="Cut along feature curves.">
        Sharp features as internal boundaries (DESIGN section 8): every point on a feature
        curve is split into one copy per fan of faces between feature edges, so the curves
        become boundary loops and the following stages (Singularity Extractor, Port Graph
        Builder, Constrained Matching) never cross them. Output: the same faces, the points
        and their copies (point array InputPointId), the feature counts and NumberOfCutPoints
        as field data. Remeshing the output leaves the curves as open seams (gluing is not
        implemented yet).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A valid quad mesh (see Quad Mesh Validator); line cells with a nonzero
          cell array FeatureEdge are feature edges given by the user.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1"
        default_values="35">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>Dihedral angle in degrees, 0 to 180, above which an interior edge is a
          feature edge; 0 turns the test off. Default 35.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CornerAngle" command="SetCornerAngle" number_of_elements="1"
        default_values="35" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>Turn angle in degrees, 0 to 180, above which a curve vertex is a corner
          (0: only combinatorial corners). Default 35.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ExtendDanglingEnds" command="SetExtendDanglingEnds"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Continue every curve that ends inside the surface straight on along its
          mesh line to the boundary, a singular vertex or another curve, and cut there too (a
          dangling end cut open is a 360° slit end whose three separatrices all become layout
          arcs). Default on.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="QuadLayout" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="SingularityExtractor" class="vtkSingularityExtractor"
      label="Singularity Extractor">
      <Documentation
        long_help="Finds the singular vertices of a quad mesh and traces its base complex."
        short_help="Singularities and base complex.">
        Second stage of QuadLayout; requires a valid quad mesh. Output Mesh: the input with
        point arrays Valence, IsBoundary, IsSingular, cell array BaseComplexPatchId and the
        counts as field data (NumberOfSingularities, NumberOfSeparatrices,
        NumberOfBaseComplexPatches, EulerCharacteristic, ...). Output Singularities: the
        singular vertices (PointId, Valence, IsBoundary). Output Separatrices: the separatrices
        of the base complex as polylines (SeparatrixId, PortFrom, PortTo, EndKind, Length).
        No parameters. Apply shows only Mesh; the eye icons show Singularities (as points)
        and Separatrices.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A valid quad mesh (see Quad Mesh Validator).</Documentation>
      </InputProperty>
      <OutputPort name="Mesh" index="0" />
      <OutputPort name="Singularities" index="1" />
      <OutputPort name="Separatrices" index="2" />
      <Hints>
        <ShowInMenu category="QuadLayout" />
        <Visibility replace_input="1" />
        <View type="None" port="1" />
        <View type="None" port="2" />
        <RepresentationType view="RenderView" type="Points" port="1" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="PortGraphBuilder" class="vtkPortGraphBuilder" label="Port Graph Builder">
      <Documentation
        long_help="Builds the port graph G: every candidate separatrix of a quad mesh and their conflicts."
        short_help="Candidate separatrices and conflicts.">
        Third stage of QuadLayout; requires a valid quad mesh. Output Mesh: the input with the
        graph's counts as field data (NumberOfGraphNodes, NumberOfGraphEdges,
        NumberOfBaseComplexEdges, NumberOf(Disjoint|Diagonal|Flat)Conflicts, Epsilon,
        GraphSeconds, ConflictSeconds). Output Port Graph: one polyline per edge of G (EdgeId,
        PortFrom, PortTo, BaseLength, OffsetLength, Side, InBaseComplex, IsDiagonal); connect
        both outputs to Constrained Matching. Apply shows only Mesh.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A valid quad mesh.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Epsilon" command="SetEpsilon" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Reduction tolerance, 0 to 1: of two candidate separatrices from the
          same port and side whose ratios offset/base differ by less than Epsilon, the longer
          one is dropped unless it is in the base complex. It shrinks the graph and its
          conflicts (about 2x at 0.05) but changes the optimum (qex_fandisk: 94 patches at 0,
          68 at 0.05), so it is reported as field data Epsilon. Default 0 (off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumMemory" command="SetMaximumMemory"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1e9" />
        <Documentation>Memory budget in MiB for the candidates and conflict pairs; past it the
          filter fails with a message instead of exhausting memory; 0 to 1e9. Default 0 (no
          limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OutputConflictPairs" command="SetOutputConflictPairs"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Add the conflicting pairs as field data ConflictPairs (can be
          large). Default off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeConflictCounts" command="SetComputeConflictCounts"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Enumerate every conflict for the counts
          NumberOf(Disjoint|Diagonal|Flat)Conflicts and ConflictSeconds; off saves that time on
          large meshes (the matching finds its conflicts itself). Default on.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0" />
      <OutputPort name="Port Graph" index="1" />
      <Hints>
        <ShowInMenu category="QuadLayout" />
        <Visibility replace_input="1" />
        <View type="None" port="1" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="ConstrainedMatching" class="vtkConstrainedMatching"
      label="Constrained Matching">
      <Documentation
        long_help="Selects the optimal set of separatrices: the minimum-weight conflict-free perfect matching of the port graph."
        short_help="Optimal separatrices.">
        Fourth stage of QuadLayout. Solves P1 on the port graph with weights BaseLength +
        Alpha OffsetLength and checks the layout of the solution. Input: the Mesh output of
        Port Graph Builder; Graph: its Port Graph output (built on that same mesh). Output:
        the selected edges as polylines with the graph's cell arrays plus Weight; field data
        Objective, BaseComplexObjective, LowerBound, Gap, SolveSeconds, Alpha, Epsilon, Status,
        Strategy, ConflictRowsUsed, Iterations, NoGoodRounds, NumberOfLayoutPatches and
        NumberOfBaseComplexPatches. Past the time limit the best layout found comes with status
        TimeLimit and its gap. Apply keeps the input mesh visible under the selection.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The quad mesh (output Mesh of Port Graph Builder).</Documentation>
      </InputProperty>
      <InputProperty name="Graph" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The port graph (output Port Graph of Port Graph Builder).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Alpha" command="SetAlpha" number_of_elements="1"
        default_values="10">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
        <Documentation>Offset weight alpha in w(e) = |base| + alpha |offset|, 0 to 1e6:
          larger values prefer straight separatrices over short ones. Default 10, the
          paper's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeLimit" command="SetTimeLimit" number_of_elements="1"
        default_values="60">
        <DoubleRangeDomain name="range" min="0.001" max="1e7" />
        <Documentation>Wall-clock limit of the solve in seconds, 0.001 to 1e7; past it the
          best layout found is returned with status TimeLimit and its gap. Default
          60.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Strategy" command="SetStrategy" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="LEMON branch-and-bound" />
          <Entry value="1" text="CBC with lazy clique rows" />
          <Entry value="2" text="CBC with all conflict pairs" />
        </EnumerationDomain>
        <Documentation>The solver engine; all three find the same optimum. Default LEMON
          branch-and-bound (fastest on most meshes); CBC with lazy clique rows is the fallback
          for meshes with many singularities; CBC with all conflict pairs is for comparison
          only.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Threads" command="SetThreads" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="256" />
        <Documentation>Threads for the CBC strategies, 1 to 256 (results stay deterministic;
          LEMON ignores it). Default 1.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RelativeGap" command="SetRelativeGap" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Stop once the relative gap (Objective - LowerBound) / max(1, Objective)
          is at most this, 0 to 1. Default 0 (prove optimality).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RemoveSingularityPairs" command="SetRemoveSingularityPairs"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Remove close valence 3-5 singularity pairs (greedily, closest first)
          when the layout stays valid; the pairs then lie inside patches. Default
          off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumPairSize" command="SetMaximumPairSize"
        number_of_elements="1" default_values="8" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>Largest candidate pair in grid steps, 1 to 100000. Default
          8.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PairWeight" command="SetPairWeight" number_of_elements="1"
        default_values="100" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1e12" />
        <Documentation>Objective increase accepted per removed pair, 0 to 1e12. Default
          100.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Selected Separatrices" index="0" />
      <OutputPort name="Singularity Pairs" index="1" />
      <Hints>
        <ShowInMenu category="QuadLayout" />
        <Visibility replace_input="0" />
        <View type="None" port="1" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="QuadLayoutRemesher" class="vtkQuadLayoutRemesher"
      label="Quad Layout Remesher">
      <Documentation
        long_help="Turns the selected separatrices into a quad layout and remeshes every patch with a K x K grid."
        short_help="Layout and remesh.">
        Last stage of QuadLayout. Input: the quad mesh; Selection: the output of Constrained
        Matching. Output Remeshed: the new quad mesh with cell array PatchId, point array
        PatchUV and the layout's field data (NumberOfLayoutPatches, NumberOfLayoutNodes,
        NumberOfLayoutArcs, GridResolution, patch quality statistics) and Verdict element
        quality (cell arrays ScaledJacobian, AspectRatio, Skew, Warpage, MinimumAngle, Area;
        their statistics for output and input in field data). Output Layout Arcs: the
        arcs as polylines (ArcId, FromNode, ToNode, LineId, IsBoundary). Output Labelled Input:
        the input mesh with cell array LayoutPatchId. Apply shows only Remeshed, as Surface
        With Edges, and hides the inputs.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The quad mesh the separatrices were selected on.</Documentation>
      </InputProperty>
      <InputProperty name="Selection" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The selected separatrices (output of Constrained
          Matching).</Documentation>
      </InputProperty>
      <IntVectorProperty name="SizingMode" command="SetSizingMode"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform Grid (K x K)" />
          <Entry value="1" text="Target Edge Length" />
          <Entry value="2" text="Target Faces" />
        </EnumerationDomain>
        <Documentation>How the patches are sized. Target Edge Length (default): chord sizing,
          a patch is n(c1) x n(c2) with n(c) = max(1, round(L(c)/h)), then smoothing on the
          input surface. Target Faces: the same for about N faces. Uniform Grid: the paper's
          K x K grid per patch, not smoothed. Default Target Edge Length.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetEdgeLength" command="SetTargetEdgeLength"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Element size h of Target Edge Length; 0 (default) = about the input's
          mean edge length (calibrated to area / h0^2 faces); 0 or more. Default 0.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TargetFaces" command="SetTargetFaces"
        number_of_elements="1" default_values="10000">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Face count N of Target Faces, 1 or more. Default 10000.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GridResolution" command="SetGridResolution"
        number_of_elements="1" default_values="9">
        <IntRangeDomain name="range" min="1" max="256" />
        <Documentation>Quads per patch side K of the Uniform Grid sizing, 1 to 256: every layout
          patch becomes a K x K grid, so the output has K^2 quads per patch. Default 9 (the paper's Figure
          1).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1"
        default_values="35">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>Dihedral angle in degrees, 0 to 180, above which an input edge is a
          feature edge that the smoothing keeps (points on it slide along it, corners stay);
          0 turns it off. Default 35.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Remeshed" index="0" />
      <OutputPort name="Layout Arcs" index="1" />
      <OutputPort name="Labelled Input" index="2" />
      <Hints>
        <ShowInMenu category="QuadLayout" />
        <Visibility replace_input="1" />
        <View type="None" port="1" />
        <View type="None" port="2" />
        <RepresentationType view="RenderView" type="Surface With Edges" port="0" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="OptimalBaseComplex" class="vtkOptimalBaseComplex"
      label="Optimal Base Complex">
      <Documentation
        long_help="The whole QuadLayout chain in one filter: quad mesh in, optimal layout and remeshed mesh out."
        short_help="Port graph, matching and remesh in one.">
        Runs Port Graph Builder, Constrained Matching and Quad Layout Remesher inside;
        changing Alpha re-runs the matching and the remesh, changing GridResolution only the
        remesh. Input: a valid quad mesh. Output Remeshed: the remeshed quad mesh (PatchId,
        PatchUV) with the field data of all three stages (NumberOfGraphEdges, Objective,
        BaseComplexObjective, Gap, Status, ...). Output Layout Arcs: ArcId, FromNode, ToNode,
        LineId, IsBoundary. Output Selected Separatrices: the matching's output. Apply shows
        only Remeshed, as Surface With Edges, and hides the input.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A valid quad mesh.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Epsilon" command="SetEpsilon" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Reduction tolerance of the port graph, 0 to 1 (see Port Graph Builder):
          larger values give a smaller graph and a faster solve but change the optimum.
          Default 0 (off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Alpha" command="SetAlpha" number_of_elements="1"
        default_values="10">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
        <Documentation>Offset weight alpha of the matching, 0 to 1e6 (see Constrained
          Matching): larger values prefer straight separatrices. Default 10.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeLimit" command="SetTimeLimit" number_of_elements="1"
        default_values="60">
        <DoubleRangeDomain name="range" min="0.001" max="1e7" />
        <Documentation>Time limit of the matching in seconds, 0.001 to 1e7; past it the best
          layout found is used (Status TimeLimit, with its Gap). Default 60.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Strategy" command="SetStrategy" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="LEMON branch-and-bound" />
          <Entry value="1" text="CBC with lazy clique rows" />
          <Entry value="2" text="CBC with all conflict pairs" />
        </EnumerationDomain>
        <Documentation>The matching's solver engine (see Constrained Matching). Default LEMON
          branch-and-bound.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Threads" command="SetThreads" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="256" />
        <Documentation>Threads for the CBC strategies, 1 to 256 (deterministic). Default
          1.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RelativeGap" command="SetRelativeGap" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Accepted relative gap of the matching, 0 to 1. Default 0 (prove
          optimality).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SizingMode" command="SetSizingMode"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform Grid (K x K)" />
          <Entry value="1" text="Target Edge Length" />
          <Entry value="2" text="Target Faces" />
        </EnumerationDomain>
        <Documentation>How the patches are sized. Target Edge Length (default): chord sizing,
          a patch is n(c1) x n(c2) with n(c) = max(1, round(L(c)/h)), then smoothing on the
          input surface. Target Faces: the same for about N faces. Uniform Grid: the paper's
          K x K grid per patch, not smoothed. Default Target Edge Length.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetEdgeLength" command="SetTargetEdgeLength"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Element size h of Target Edge Length; 0 (default) = about the input's
          mean edge length (calibrated to area / h0^2 faces); 0 or more. Default 0.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TargetFaces" command="SetTargetFaces"
        number_of_elements="1" default_values="10000">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Face count N of Target Faces, 1 or more. Default 10000.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GridResolution" command="SetGridResolution"
        number_of_elements="1" default_values="9">
        <IntRangeDomain name="range" min="1" max="256" />
        <Documentation>Quads per patch side K of the remesh's Uniform Grid sizing, 1 to 256 (K^2
          quads per patch); changing it re-runs only the remesh. Default 9.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1"
        default_values="35">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>Dihedral angle in degrees, 0 to 180, above which an input edge is a
          feature edge that the remesh's smoothing keeps (points on it slide along it, corners
          stay); 0 turns it off. Default 35.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Remeshed" index="0" />
      <OutputPort name="Layout Arcs" index="1" />
      <OutputPort name="Selected Separatrices" index="2" />
      <Hints>
        <ShowInMenu category="QuadLayout" />
        <Visibility replace_input="1" />
        <View type="None" port="1" />
        <View type="None" port="2" />
        <RepresentationType view="RenderView" type="Surface With Edges" port="0" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
