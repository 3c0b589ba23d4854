// Round trip of `quadlayout run --export exo`: DIR/remeshed.exo read back by VTK's
// vtkExodusIIReader (the element type through the Exodus library's ex_get_block) and compared
// with DIR/remeshed.vtp (vtkXMLPolyDataReader) and DIR/stats.json (boundary_loops of the input,
// which the remesh keeps).
//
//   QuadLayoutExodusRoundTrip DIR [THICKNESS]
//
// Checks: node and element counts; one SHELL4 block per PatchId value named PATCH_<id>; the
// element number map takes every element back to a cell with the same points; one node set per
// boundary loop named BOUNDARY_<l>, together the boundary points of the VTP; the element set
// ALL_ELEMENTS; coordinates bit for bit; with THICKNESS, the block attribute THICKNESS. Prints
// the counts read and PASSED, or the mismatches and exit code 1.
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObjectTreeIterator.h>
#include <vtkExodusIIReader.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtk_exodusII.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
int failures = 0;

void check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cout << "FAIL exo: " << what << "\n";
    ++failures;
  }
}

int boundaryLoopsOfStats(const std::string& file)
{
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::smatch match;
  const std::string content = text.str();
  return std::regex_search(content, match, std::regex("\"boundary_loops\": ([0-9]+)"))
    ? std::stoi(match[1])
    : -1;
}

/// Points of `mesh` on an edge used by one cell.
std::set<vtkIdType> boundaryPoints(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      ++uses[std::minmax(ids->GetId(k), ids->GetId((k + 1) % ids->GetNumberOfIds()))];
  }
  std::set<vtkIdType> points;
  for (const auto& entry : uses)
    if (entry.second == 1)
    {
      points.insert(entry.first.first);
      points.insert(entry.first.second);
    }
  return points;
}

/// The leaves under the top-level block named `name` ("Element Blocks", "Node Sets").
std::vector<vtkUnstructuredGrid*> leavesOf(vtkMultiBlockDataSet* output, const char* name)
{
  std::vector<vtkUnstructuredGrid*> leaves;
  for (unsigned int b = 0; b < output->GetNumberOfBlocks(); ++b)
  {
    vtkInformation* info = output->GetMetaData(b);
    auto* group = vtkMultiBlockDataSet::SafeDownCast(output->GetBlock(b));
    if (!group || !info->Has(vtkCompositeDataSet::NAME()) ||
      std::string(info->Get(vtkCompositeDataSet::NAME())) != name)
      continue;
    for (unsigned int k = 0; k < group->GetNumberOfBlocks(); ++k)
      if (auto* grid = vtkUnstructuredGrid::SafeDownCast(group->GetBlock(k)))
        leaves.push_back(grid);
  }
  return leaves;
}

std::string elementTypeOfFirstBlock(const std::string& file, int blockId)
{
  int computeWordSize = sizeof(double), storageWordSize = 0;
  float version = 0;
  const int exo = ex_open(file.c_str(), EX_READ, &computeWordSize, &storageWordSize, &version);
  if (exo < 0)
    return "(cannot open)";
  char type[MAX_STR_LENGTH + 1] = "";
  int64_t entries = 0, nodes = 0, edges = 0, faces = 0, attributes = 0;
  ex_get_block(exo, EX_ELEM_BLOCK, blockId, type, &entries, &nodes, &edges, &faces, &attributes);
  ex_close(exo);
  return type;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::cerr << "usage: QuadLayoutExodusRoundTrip DIR [THICKNESS]\n";
    return 2;
  }
  const std::string directory = argv[1];
  const double thickness = argc > 2 ? std::atof(argv[2]) : 0.0;
  vtkNew<vtkXMLPolyDataReader> vtp;
  vtp->SetFileName((directory + "/remeshed.vtp").c_str());
  vtp->Update();
  vtkPolyData* mesh = vtp->GetOutput();
  vtkDataArray* patchIds = mesh->GetCellData()->GetArray("PatchId");
  std::set<int> patches;
  for (vtkIdType c = 0; patchIds && c < patchIds->GetNumberOfTuples(); ++c)
    patches.insert(static_cast<int>(patchIds->GetComponent(c, 0)));
  const int loops = boundaryLoopsOfStats(directory + "/stats.json");

  const std::string file = directory + "/remeshed.exo";
  vtkNew<vtkExodusIIReader> reader;
  reader->SetFileName(file.c_str());
  reader->UpdateInformation();
  reader->SetSqueezePoints(false); // every block keeps all nodes, in file order
  reader->GenerateGlobalElementIdArrayOn();
  // Node sets are loaded; the element set is checked by its metadata (name, size) only: VTK
  // 9.1's reader fails to build an element set's cells when points are not squeezed.
  for (int s = 0; s < reader->GetNumberOfObjects(vtkExodusIIReader::NODE_SET); ++s)
    reader->SetObjectStatus(vtkExodusIIReader::NODE_SET, s, 1);
  // The first attribute only: VTK 9.1's reader lists b + 1 attributes for block b (its list is
  // not reset between blocks) and fails on the extra ones; the file has one per block.
  int thicknessAttributes = 0;
  for (int b = 0; b < reader->GetNumberOfObjects(vtkExodusIIReader::ELEM_BLOCK); ++b)
    if (reader->GetNumberOfObjectAttributes(vtkExodusIIReader::ELEM_BLOCK, b) > 0 &&
      std::string(reader->GetObjectAttributeName(vtkExodusIIReader::ELEM_BLOCK, b, 0)) ==
        "THICKNESS")
    {
      reader->SetObjectAttributeStatus(vtkExodusIIReader::ELEM_BLOCK, b, 0, 1);
      ++thicknessAttributes;
    }
  reader->Update();
  auto* output = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));

  const int nodes = reader->GetNumberOfNodesInFile();
  const int elements = reader->GetNumberOfElementsInFile();
  const int blocks = reader->GetNumberOfObjects(vtkExodusIIReader::ELEM_BLOCK);
  const int nodeSets = reader->GetNumberOfObjects(vtkExodusIIReader::NODE_SET);
  const int elementSets = reader->GetNumberOfObjects(vtkExodusIIReader::ELEM_SET);
  check(nodes == mesh->GetNumberOfPoints(), "node count " + std::to_string(nodes));
  check(elements == mesh->GetNumberOfCells(), "element count " + std::to_string(elements));
  check(blocks == static_cast<int>(patches.size()), "block count " + std::to_string(blocks));
  check(nodeSets == loops, "node set count " + std::to_string(nodeSets));
  check(elementSets == 1 &&
      std::string(reader->GetObjectName(vtkExodusIIReader::ELEM_SET, 0)) == "ALL_ELEMENTS" &&
      reader->GetNumberOfEntriesInObject(vtkExodusIIReader::ELEM_SET, 0) == elements,
    "no element set ALL_ELEMENTS of every element");

  std::set<std::string> blockNames, expectedNames;
  for (const int p : patches)
    expectedNames.insert("PATCH_" + std::to_string(p));
  for (int b = 0; b < blocks; ++b)
    blockNames.insert(reader->GetObjectName(vtkExodusIIReader::ELEM_BLOCK, b));
  check(blockNames == expectedNames, "block names are not PATCH_<PatchId>");
  const std::string type =
    elementTypeOfFirstBlock(file, reader->GetObjectId(vtkExodusIIReader::ELEM_BLOCK, 0));
  check(type == "SHELL4", "element type " + type);

  // Coordinates and connectivity, block by block, through the element number map.
  const std::vector<vtkUnstructuredGrid*> grids = leavesOf(output, "Element Blocks");
  check(static_cast<int>(grids.size()) == blocks, "element block outputs");
  double worst = 0.0;
  vtkIdType mismatched = 0, thick = 0;
  vtkNew<vtkIdList> a, b;
  for (vtkUnstructuredGrid* grid : grids)
  {
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints() && i < mesh->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3];
      grid->GetPoint(i, p);
      mesh->GetPoint(i, q);
      worst =
        std::max({ worst, std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2]) });
    }
    vtkDataArray* ids = grid->GetCellData()->GetArray("GlobalElementId");
    vtkDataArray* thicknesses = grid->GetCellData()->GetArray("THICKNESS");
    for (vtkIdType c = 0; ids && c < grid->GetNumberOfCells(); ++c)
    {
      grid->GetCellPoints(c, a);
      mesh->GetCellPoints(static_cast<vtkIdType>(ids->GetComponent(c, 0)) - 1, b);
      bool same = a->GetNumberOfIds() == b->GetNumberOfIds();
      for (vtkIdType k = 0; same && k < a->GetNumberOfIds(); ++k)
        same = a->GetId(k) == b->GetId(k);
      mismatched += same ? 0 : 1;
      thick += thicknesses && thicknesses->GetComponent(c, 0) == thickness ? 1 : 0;
    }
    check(ids != nullptr, "no GlobalElementId (element number map)");
  }
  check(worst == 0.0, "coordinates differ by " + std::to_string(worst));
  check(
    mismatched == 0, std::to_string(mismatched) + " elements with other points than their cell");
  check(thicknessAttributes == (thickness > 0 ? blocks : 0),
    std::to_string(thicknessAttributes) + " blocks with the attribute THICKNESS");
  if (thickness > 0)
    check(thick == elements,
      std::to_string(thick) + " elements with THICKNESS " + std::to_string(thickness));

  std::set<vtkIdType> inSets;
  std::set<std::string> setNames;
  for (int s = 0; s < nodeSets; ++s)
    setNames.insert(reader->GetObjectName(vtkExodusIIReader::NODE_SET, s));
  for (vtkUnstructuredGrid* set : leavesOf(output, "Node Sets")) // a vertex per member
    for (vtkIdType c = 0; c < set->GetNumberOfCells(); ++c)
    {
      set->GetCellPoints(c, a);
      for (vtkIdType k = 0; k < a->GetNumberOfIds(); ++k)
        inSets.insert(a->GetId(k)); // not squeezed: the file's node index
    }
  std::set<std::string> expectedSetNames;
  for (int l = 0; l < loops; ++l)
    expectedSetNames.insert("BOUNDARY_" + std::to_string(l));
  check(setNames == expectedSetNames, "node set names are not BOUNDARY_0..");
  const std::set<vtkIdType> boundary = boundaryPoints(mesh);
  check(inSets == boundary,
    "node sets hold " + std::to_string(inSets.size()) + " points, boundary " +
      std::to_string(boundary.size()));

  std::cout << "exo: vtkExodusIIReader read " << nodes << " nodes, " << elements << " " << type
            << " elements, " << blocks << " PATCH_ element blocks, " << elementSets
            << " element set, " << nodeSets << " BOUNDARY_ node sets (" << inSets.size()
            << " nodes); coordinates bit for bit: " << (worst == 0.0 ? "yes" : "no") << "\n";
  std::cout << (failures ? "FAILED" : "PASSED") << "\n";
  return failures ? 1 : 0;
}
