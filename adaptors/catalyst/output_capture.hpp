// A VTK output window that, while capturing, keeps what VTK and Python print (so a
// failing pipeline's traceback can be summarised in one line and logged in full) and
// otherwise passes text to standard error.
#pragma once

#include <vtkOutputWindow.h>

#include <string>

namespace df::catalyst {

class OutputCapture : public vtkOutputWindow {
 public:
  static OutputCapture* New();
  vtkTypeMacro(OutputCapture, vtkOutputWindow)

      void DisplayText(const char* text) override;

  // Also captures what is written to file descriptor 2 meanwhile (Python prints its
  // tracebacks there directly).
  void Start();
  std::string Stop();

 protected:
  OutputCapture() = default;
  ~OutputCapture() override;

 private:
  bool capturing_ = false;
  std::string buffer_;
  int saved_stderr_ = -1;
  int file_ = -1;
};

// One line from a Python traceback: "NameError: name 'x' is not defined (broken.py,
// line 12)", or the last non-empty line if no exception line is found.
std::string python_error_summary(const std::string& text);

}  // namespace df::catalyst
