/**
 * @file    vtkQuadMeshFEMExport.h
 * @brief   private: the four format writers behind vtkQuadMeshFEMWriter
 *
 * Each writes a checked vtkQuadMeshFEMModel to `path` (a temporary name chosen by the writer,
 * which renames it afterwards) and returns false with the reason in `error`. `thickness` > 0
 * adds the shell section with the placeholder material; 0 writes geometry and sets only.
 * Not wrapped, not installed.
 *
 * - Exodus II (vtkQuadMeshExodusExport.cxx): the Exodus II library VTK ships (VTK::exodusII).
 * - Gmsh MSH 4.1 (vtkQuadMeshGmshExport.cxx): Gmsh's C++ API, one model per write.
 * - Abaqus .inp and Nastran .bdf (vtkQuadMeshAbaqusExport.cxx, vtkQuadMeshNastranExport.cxx):
 *   written directly; why Gmsh's own writers do not serve is said in those files.
 */
#ifndef vtkQuadMeshFEMExport_h
#define vtkQuadMeshFEMExport_h

#include <cstdio>
#include <functional>
#include <string>

struct vtkQuadMeshFEMModel;

/// The text formats' common frame (Abaqus, Nastran): opens `path`, lets `body` write to it and
/// closes it, false with "cannot open the file" or "the disk refused the data" (any stream
/// error during `body`, or a failing close: a full disk often shows only there) in `error`.
bool vtkQuadMeshWriteTextFile(const std::string& path,
  std::string& error,
  const std::function<void(FILE*)>& body);

bool vtkQuadMeshWriteExodus(const vtkQuadMeshFEMModel& model,
  double thickness,
  const std::string& path,
  std::string& error);
bool vtkQuadMeshWriteGmsh(const vtkQuadMeshFEMModel& model,
  double thickness,
  const std::string& path,
  std::string& error);
bool vtkQuadMeshWriteAbaqus(const vtkQuadMeshFEMModel& model,
  double thickness,
  const std::string& path,
  std::string& error);
bool vtkQuadMeshWriteNastran(const vtkQuadMeshFEMModel& model,
  double thickness,
  const std::string& path,
  std::string& error);

#endif
