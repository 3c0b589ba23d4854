<ServerManagerConfiguration>
  <!-- QuadLayout's readers (File | Open through ReaderFactory) and its OFF writer
       (File | Save Data through WriterFactory). -->
  <ProxyGroup name="sources">
    <SourceProxy name="QuadMeshOFFReader" class="vtkQuadMeshOFFReader"
      label="Quad Mesh OFF Reader">
      <Documentation
        long_help="Reads an ASCII Object File Format (.off) surface, keeping its polygons as they are."
        short_help="Read an .off surface.">
        Reads the Geomview OFF family (OFF, NOFF, COFF, CNOFF, STOFF, 4OFF, nOFF) as polydata
        with double points and one polygon per face, of any size and in file order; normals,
        colours and texture coordinates are ignored. Errors name the file and the line.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0"
        number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The .off file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="OFF quad mesh files (QuadLayout)" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="QuadMeshOBJReader" class="vtkQuadMeshOBJReader"
      label="Quad Mesh OBJ Reader">
      <Documentation
        long_help="Reads the vertices and faces of a Wavefront .obj file, keeping point ids and polygons."
        short_help="Read an .obj surface with its connectivity.">
        Choose this reader, not the Wavefront OBJ Reader, when File | Open asks which reader
        to use for a mesh you want to give to QuadLayout. When the faces carry vt or vn
        indices, ParaView's Wavefront OBJ Reader gives every face its own copies of its
        vertices: crane_spot_quad.obj (2930 vertices, 2928 quads) reads as 11712 points and
        2928 separate quads, a "valid" mesh with 2928 components and no singularity. This
        reader keeps one point per v line whatever the vt/vn indices (the connectivity
        QuadLayout needs), and one polygon per f line of any size; negative indices and mixed
        index forms work; texture coordinates, normals, groups and materials are ignored.
        l lines become line cells marked by the cell array FeatureEdge: feature edges the
        feature filters keep at any angle. Errors name the file and the line.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0"
        number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The .obj file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="obj"
          file_description="Wavefront OBJ quad mesh files (QuadLayout, keeps connectivity)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="writers">
    <WriterProxy name="QuadMeshOFFWriter" class="vtkQuadMeshOFFWriter"
      label="Quad Mesh OFF Writer">
      <Documentation short_help="Write polygons as an ASCII .off file.">
        Writes the points and polygons of a polydata as ASCII OFF, coordinates in the shortest
        text that reads back to the same double; other cells and all arrays are not written.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The polydata whose points and polygons are written.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .off file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0" />
        <Property name="FileName" show="0" />
        <WriterFactory extensions="off" file_description="OFF quad mesh (QuadLayout)" />
      </Hints>
    </WriterProxy>
    <WriterProxy name="QuadMeshFEMWriter" class="vtkQuadMeshFEMWriter"
      label="Quad Mesh FEM Shell Writer">
      <Documentation short_help="Write a remeshed quad surface for finite-element solvers.">
        Writes 4-node shells by the extension: .exo/.e Exodus II (SHELL4 blocks), .inp Abaqus
        (S4R), .bdf/.nas Nastran (CQUAD4), .msh Gmsh 4.1; one element set per PatchId value
        (PATCH_id), ALL_ELEMENTS, one node set per boundary loop (BOUNDARY_l). Coordinates are
        in the input's units.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The quad surface to write: the Remeshed output of Quad Layout Remesher
          or Optimal Base Complex (4-node quads with a PatchId cell array).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The file to write; its extension selects the format.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="ShellThickness" command="SetShellThickness"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Shell thickness in the input's length unit; above 0 the shell section
          (Abaqus, Nastran) or the THICKNESS attribute (Exodus) is written, with a material
          named PLACEHOLDER_MATERIAL to be replaced; 0 or more. Default 0 (no section).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="PatchIdArrayName" command="SetPatchIdArrayName"
        number_of_elements="1" default_values="PatchId">
        <Documentation>The integer cell array that numbers the patches (one element set
          PATCH_id per value). Default PatchId.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0" />
        <Property name="FileName" show="0" />
        <WriterFactory extensions="exo e inp bdf nas msh"
          file_description="FEM quad shells: Exodus II, Abaqus, Nastran, Gmsh (QuadLayout)" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
