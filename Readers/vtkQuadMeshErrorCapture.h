/**
 * @class   vtkQuadMeshErrorCapture
 * @brief   private: collects the errors and warnings of an inner reader or writer
 *
 * vtkQuadMeshReader and vtkQuadMeshWriter delegate to other algorithms. Watching one with this
 * command keeps its messages off the output window, so that the outer algorithm can report them
 * once, with the file name, through its own vtkErrorMacro. Not wrapped, not installed.
 */
#ifndef vtkQuadMeshErrorCapture_h
#define vtkQuadMeshErrorCapture_h

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkObject.h>

#include <sstream>
#include <string>

class vtkQuadMeshErrorCapture : public vtkCommand
{
public:
  static vtkQuadMeshErrorCapture* New() { return new vtkQuadMeshErrorCapture; }
  vtkTypeMacro(vtkQuadMeshErrorCapture, vtkCommand);

  /// Observe errors and warnings of `algorithm` and errors of its executive.
  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this);
    algorithm->AddObserver(vtkCommand::WarningEvent, this);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
  }

  /// Observe errors and warnings of any other object (e.g. a parser inside a reader).
  void WatchObject(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }

  void Execute(vtkObject* caller, unsigned long event, void* callData) override
  {
    const std::string text = Strip(callData ? static_cast<const char*>(callData) : "", caller);
    if (event == vtkCommand::ErrorEvent)
    {
      this->Failed = true;
      if (!vtkExecutive::SafeDownCast(caller)) // the executive only repeats "returned failure"
      {
        Append(this->Errors, text);
      }
    }
    else if (event == vtkCommand::WarningEvent)
    {
      Append(this->Warnings, text);
    }
  }

  bool Failed = false;
  std::string Errors;   ///< messages without the "ERROR: In file, line" and "Class (0x..): " parts
  std::string Warnings; ///< likewise

private:
  vtkQuadMeshErrorCapture() = default;

  /// The message of vtkErrorMacro/vtkWarningMacro text without its source location and sender
  /// ("ERROR: In <file>, line <n>\n<class> (<address>): "), the sender's part rebuilt from the
  /// caller as those macros write it.
  static std::string Strip(std::string text, vtkObject* caller)
  {
    std::ostringstream sender;
    sender << caller->GetClassName() << " (" << static_cast<void*>(caller) << "): ";
    const std::size_t at = text.find(sender.str());
    if (at != std::string::npos)
    {
      text.erase(0, at + sender.str().size());
    }
    else if (text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0)
    {
      const std::size_t newline = text.find('\n');
      text = newline == std::string::npos ? std::string() : text.substr(newline + 1);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    return text;
  }

  static void Append(std::string& all, const std::string& text)
  {
    if (!text.empty())
    {
      all += (all.empty() ? "" : "; ") + text;
    }
  }
};

#endif
