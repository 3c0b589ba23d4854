// `quadlayout batch LIST|DIR -o DIR [run options] [--force]`: `run` on many meshes, one output
// folder each, plus summary.csv and summary.json. Under mpirun (when built with MPI) the meshes
// are dealt over the ranks; every rank writes only its meshes' folders, and rank 0 builds the
// summary from the folders after a barrier, so the summary is the same whether the meshes ran
// in one process, many, or in an earlier (skipped) run.
#include "CommandLine.h"
#include "JsonWriter.h"
#include "StagePipeline.h"
#include "StatsCommand.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <sys/stat.h>

#include <dirent.h>

#ifdef QUADLAYOUT_WITH_MPI
#define OMPI_SKIP_MPICXX 1 // the C API only: the deprecated C++ bindings need libmpi_cxx
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace qlcli
{

namespace
{
const std::vector<std::string> runFlags = { "no-picture" };
const std::vector<std::string>
  runValued = { "alpha", "epsilon", "grid", "time-limit", "strategy", "threads", "feature-angle" };

bool isDirectory(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

bool isFile(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

bool hasMeshExtension(const std::string& name)
{
  for (const char* extension : { ".obj", ".off", ".ply", ".vtk", ".vtp" })
  {
    const std::string e = extension;
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
      return true;
  }
  return false;
}

/// The meshes of a folder (by extension, sorted by name) or of a list file (one path a line;
/// blank lines and lines starting with '#' skipped; relative paths are relative to the list).
std::vector<std::string> meshesOf(const std::string& source)
{
  std::vector<std::string> meshes;
  if (isDirectory(source))
  {
    DIR* folder = opendir(source.c_str());
    if (!folder)
      throw InputError("cannot read the folder " + source);
    while (const dirent* entry = readdir(folder))
      if (hasMeshExtension(entry->d_name) && isFile(source + "/" + entry->d_name))
        meshes.push_back(source + "/" + entry->d_name);
    closedir(folder);
    std::sort(meshes.begin(), meshes.end());
    return meshes;
  }
  std::ifstream list(source);
  if (!list)
    throw InputError("cannot read the mesh list " + source);
  const size_t slash = source.rfind('/');
  const std::string base = slash == std::string::npos ? "" : source.substr(0, slash + 1);
  std::string line;
  while (std::getline(list, line))
  {
    line.erase(0, line.find_first_not_of(" \t\r"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (line.empty() || line[0] == '#')
      continue;
    meshes.push_back(line[0] == '/' ? line : base + line);
  }
  return meshes;
}

/// One output folder name per mesh: the file name without extension, made unique by a
/// numeric suffix when two meshes share a name.
std::vector<std::string> folderNames(const std::vector<std::string>& meshes)
{
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (const std::string& mesh : meshes)
  {
    const size_t slash = mesh.rfind('/');
    std::string stem = slash == std::string::npos ? mesh : mesh.substr(slash + 1);
    stem = stem.substr(0, stem.rfind('.'));
    std::string name = stem;
    for (int k = 2; taken.count(name); ++k)
      name = stem + "-" + std::to_string(k);
    taken.insert(name);
    names.push_back(name);
  }
  return names;
}

/// The text after `"key": ` in a stats.json (after `after` when given), up to ',' or newline.
std::string jsonValue(const std::string& json, const std::string& key, const std::string& after)
{
  size_t from = after.empty() ? 0 : json.find("\"" + after + "\"");
  if (from == std::string::npos)
    return "";
  const size_t at = json.find("\"" + key + "\": ", from);
  if (at == std::string::npos)
    return "";
  const size_t begin = at + key.size() + 4;
  std::string value = json.substr(begin, json.find_first_of(",\n}", begin) - begin);
  if (value.size() >= 2 && value.front() == '"')
    value = value.substr(1, value.size() - 2);
  return value;
}

std::string readWhole(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The message a failed run left in `folder`, without its final newline.
std::string readError(const std::string& folder)
{
  std::string error = readWhole(folder + "/error.txt");
  while (!error.empty() && error.back() == '\n')
    error.pop_back();
  return error;
}

/// Runs `run` on one mesh into `folder`; a failure leaves error.txt (its message) instead of
/// stats.json. `run`'s table on stdout is swallowed: the batch prints one line per mesh.
void runOne(const std::string& mesh, const std::string& folder, const Arguments& arguments)
{
  std::vector<std::string> words = { "quadlayout", "run", mesh, "-o", folder };
  for (const std::string& flag : runFlags)
    if (arguments.has(flag))
      words.push_back("--" + flag);
  for (const std::string& name : runValued)
    if (arguments.has(name))
    {
      words.push_back("--" + name);
      words.push_back(arguments.text(name, ""));
    }
  std::vector<char*> argv;
  for (std::string& word : words)
    argv.push_back(&word[0]);
  std::remove((folder + "/error.txt").c_str());
  std::string error;
  std::ostringstream swallowed;
  std::streambuf* const standardOutput = std::cout.rdbuf(swallowed.rdbuf());
  try
  {
    runRun(static_cast<int>(argv.size()), argv.data(), 2);
  }
  catch (const UsageError&)
  {
    std::cout.rdbuf(standardOutput);
    throw; // the options are wrong for every mesh: stop
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }
  std::cout.rdbuf(standardOutput);
  if (error.empty())
    return;
  mkdir(folder.c_str(), 0755);
  std::ofstream(folder + "/error.txt") << error << "\n";
}

/// A number of stats.json as written: `null` (how the writer gives an infinite or NaN figure,
/// e.g. the aspect ratio of a patch with sides of zero length) stays unknown, NaN, so the summary
/// writes null again instead of atof's 0.
double jsonNumber(const std::string& text)
{
  if (text.empty() || text == "null")
    return std::numeric_limits<double>::quiet_NaN();
  return std::atof(text.c_str());
}

/// The summary row of one mesh, from its folder: stats.json if complete, else error.txt.
JsonObject summaryRow(const std::string& mesh, const std::string& folder)
{
  JsonObject row;
  row.add("mesh", mesh);
  row.add("output", folder);
  const std::string stats = readWhole(folder + "/stats.json");
  if (stats.empty())
  {
    const std::string error = readError(folder);
    row.add("status", "Error");
    row.add("error", error.empty() ? std::string("no output (the run did not finish)") : error);
    return row;
  }
  row.add("status", jsonValue(stats, "status", ""));
  row.add("layout_patches", std::atoll(jsonValue(stats, "layout_patches", "").c_str()));
  row.add("objective", jsonNumber(jsonValue(stats, "objective", "")));
  row.add("gap", jsonNumber(jsonValue(stats, "gap", "")));
  row.add("aspect_ratio_mean", jsonNumber(jsonValue(stats, "mean", "patch_aspect_ratio")));
  row.add("aspect_ratio_max", jsonNumber(jsonValue(stats, "max", "patch_aspect_ratio")));
  row.add("seconds", jsonNumber(jsonValue(stats, "total_seconds", "")));
  return row;
}

std::string csvField(std::string text)
{
  if (text.find_first_of(",\"\n") == std::string::npos)
    return text;
  for (size_t at = text.find('"'); at != std::string::npos; at = text.find('"', at + 2))
    text.insert(at, "\"");
  return "\"" + text + "\"";
}

/// summary.csv and summary.json of every mesh, in the order of the list.
int writeSummary(const std::vector<std::string>& meshes,
  const std::vector<std::string>& folders,
  const std::string& output)
{
  std::ofstream csv(output + "/summary.csv");
  std::ofstream json(output + "/summary.json");
  csv << "mesh,status,layout_patches,objective,gap,aspect_ratio_mean,aspect_ratio_max,seconds,"
         "error\n";
  json << "{\n  \"meshes\": [\n";
  int failed = 0;
  for (size_t i = 0; i < meshes.size(); ++i)
  {
    const std::string stats = readWhole(folders[i] + "/stats.json");
    const JsonObject row = summaryRow(meshes[i], folders[i]);
    json << (i ? ",\n" : "") << "    ";
    row.write(json, 2);
    if (stats.empty())
    {
      ++failed;
      csv << csvField(meshes[i]) << ",Error,,,,,,," << csvField(readError(folders[i])) << "\n";
      continue;
    }
    csv << csvField(meshes[i]) << "," << jsonValue(stats, "status", "") << ","
        << jsonValue(stats, "layout_patches", "") << "," << jsonValue(stats, "objective", "") << ","
        << jsonValue(stats, "gap", "") << "," << jsonValue(stats, "mean", "patch_aspect_ratio")
        << "," << jsonValue(stats, "max", "patch_aspect_ratio") << ","
        << jsonValue(stats, "total_seconds", "") << ",\n";
  }
  json << "\n  ],\n  \"meshes_total\": " << meshes.size() << ",\n  \"meshes_failed\": " << failed
       << "\n}\n";
  if (!csv || !json)
    throw InputError("cannot write the summary into " + output);
  return failed;
}

/// Rank and size of the MPI job when started by mpirun (and built with MPI), else 0 and 1.
struct Ranks
{
  int rank = 0;
  int size = 1;
  bool mpi = false;
};

Ranks startRanks(int& argc, char**& argv)
{
  Ranks ranks;
#ifdef QUADLAYOUT_WITH_MPI
  // Only under a launcher: a plain `quadlayout batch` must not need an MPI runtime.
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK"))
  {
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &ranks.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks.size);
    ranks.mpi = true;
  }
#else
  (void)argc;
  (void)argv;
#endif
  return ranks;
}

void waitForAllRanks(const Ranks& ranks)
{
#ifdef QUADLAYOUT_WITH_MPI
  if (ranks.mpi)
    MPI_Barrier(MPI_COMM_WORLD);
#else
  (void)ranks;
#endif
}

void stopRanks(const Ranks& ranks)
{
#ifdef QUADLAYOUT_WITH_MPI
  if (ranks.mpi)
    MPI_Finalize();
#else
  (void)ranks;
#endif
}
} // namespace

//------------------------------------------------------------------------------
int runBatch(int argc, char** argv, int first)
{
  std::vector<std::string> flags = runFlags;
  flags.push_back("force");
  std::vector<std::string> valued = runValued;
  valued.push_back("output");
  const Arguments arguments(argc, argv, first, flags, valued);
  if (arguments.positional().size() != 1)
    throw UsageError("batch needs one mesh list or folder: quadlayout batch LIST|DIR -o DIR");
  const std::string output = arguments.text("output", "");
  if (output.empty())
    throw UsageError("batch needs an output directory: -o DIR");
  const std::vector<std::string> meshes = meshesOf(arguments.positional()[0]);
  if (meshes.empty())
    throw InputError("no meshes in " + arguments.positional()[0]);
  const std::vector<std::string> names = folderNames(meshes);
  std::vector<std::string> folders;
  for (const std::string& name : names)
    folders.push_back(output + "/" + name);

  Ranks ranks = startRanks(argc, argv);
  if (ranks.rank == 0)
    mkdir(output.c_str(), 0755);
  waitForAllRanks(ranks);
  if (!isDirectory(output))
    throw InputError("cannot create the output directory " + output);
  const std::string who = ranks.size > 1 ? "rank " + std::to_string(ranks.rank) + " " : "";
  for (size_t i = ranks.rank; i < meshes.size(); i += ranks.size)
  {
    const bool complete = isFile(folders[i] + "/stats.json");
    if (complete && !arguments.has("force"))
    {
      std::cout << who << "[" << i + 1 << "/" << meshes.size() << "] " << names[i]
                << ": complete, skipped (--force reruns it)" << std::endl;
      continue;
    }
    std::remove((folders[i] + "/stats.json").c_str()); // incomplete until the run rewrites it
    const auto start = std::chrono::steady_clock::now();
    runOne(meshes[i], folders[i], arguments);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const bool ok = isFile(folders[i] + "/stats.json");
    const std::string error = readError(folders[i]);
    std::cout << who << "[" << i + 1 << "/" << meshes.size() << "] " << names[i] << ": "
              << (ok ? "done" : "failed: " + error) << " in " << seconds << " s" << std::endl;
  }
  waitForAllRanks(ranks);
  int failed = 0;
  if (ranks.rank == 0)
  {
    failed = writeSummary(meshes, folders, output);
    std::cout << "quadlayout: " << meshes.size() - failed << " of " << meshes.size()
              << " meshes done, summary in " << output << "/summary.{csv,json}" << std::endl;
  }
  stopRanks(ranks);
  return failed == 0 ? 0 : 1;
}

} // namespace qlcli
