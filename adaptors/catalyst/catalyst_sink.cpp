#include "catalyst/catalyst_sink.hpp"

#include "catalyst/output_capture.hpp"
#include "vtk/polydata.hpp"

#include <vtkCPDataDescription.h>
#include <vtkCPInputDataDescription.h>
#include <vtkCPProcessor.h>
#include <vtkCPPythonScriptV2Pipeline.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPythonInterpreter.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <sstream>

namespace df::catalyst {

namespace {

// ParaView installs its logger's handlers for SIGINT and SIGTERM when it starts (on the
// first pipeline call), which end the process without the run's own stop, and so without
// its checkpoint: whatever handled them before a ParaView call handles them after it.
class KeepStopHandlers {
 public:
  KeepStopHandlers() {
    sigaction(SIGINT, nullptr, &int_);
    sigaction(SIGTERM, nullptr, &term_);
  }
  ~KeepStopHandlers() {
    sigaction(SIGINT, &int_, nullptr);
    sigaction(SIGTERM, &term_, nullptr);
  }
  KeepStopHandlers(const KeepStopHandlers&) = delete;
  KeepStopHandlers& operator=(const KeepStopHandlers&) = delete;

 private:
  struct sigaction int_ {}, term_ {};
};

constexpr int kMaxFailures = 5;  // a pipeline failing this often is switched off

vtkSmartPointer<vtkImageData> make_bed(const StateView& s) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  const BedView& b = s.bed;
  if (b.dims[0] == 0) {
    img->SetDimensions(1, 1, 1);
    return img;
  }
  // points at cell centres in the bed plane (x, y); a 2-D case's bed is a row along x
  img->SetDimensions(b.dims[0], b.dims[1], 1);
  img->SetSpacing(b.cell, b.cell, 1.0);
  img->SetOrigin(b.origin[0] + 0.5 * b.cell, s.dimension == 3 ? b.origin[1] + 0.5 * b.cell : 0.0, 0.0);
  const vtkIdType n = static_cast<vtkIdType>(b.dims[0]) * b.dims[1];
  for (const auto& f : b.fields) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(f.name.c_str());
    a->SetArray(static_cast<double*>(const_cast<void*>(f.data)), n, 1);
    img->GetPointData()->AddArray(a);
  }
  return img;
}

vtkSmartPointer<vtkTable> make_table(const StateView& s) {
  auto t = vtkSmartPointer<vtkTable>::New();
  auto column = [&](const std::string& name, double v) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name.c_str());
    a->InsertNextValue(v);
    t->AddColumn(a);
  };
  column("time", s.time);
  column("step", static_cast<double>(s.step));
  column("dt", s.dt);
  for (std::size_t k = 0; k < s.diagnostics.names.size(); ++k) column(s.diagnostics.names[k], s.diagnostics.values[k]);
  return t;
}

void set_env(const char* name, const std::string& value) { setenv(name, value.c_str(), 1); }

std::string pair_text(const std::array<Real, 2>& v) {
  std::ostringstream o;
  o.precision(10);
  o << v[0] << ',' << v[1];
  return o.str();
}

// The final bed, one row per cell: x, y and every bed field (the summary's erosion profile).
void write_bed(const StateView& s, const std::filesystem::path& path) {
  const BedView& b = s.bed;
  std::ofstream out(path);
  out.precision(8);
  out << "x,y";
  for (const auto& f : b.fields) out << ',' << f.name;
  out << '\n';
  for (int j = 0; j < b.dims[1]; ++j)
    for (int i = 0; i < b.dims[0]; ++i) {
      const std::size_t k =
          static_cast<std::size_t>(j) * static_cast<std::size_t>(b.dims[0]) + static_cast<std::size_t>(i);
      out << b.origin[0] + (i + 0.5) * b.cell << ',' << (s.dimension == 3 ? b.origin[1] + (j + 0.5) * b.cell : 0.0);
      for (const auto& f : b.fields) out << ',' << static_cast<const double*>(f.data)[k];
      out << '\n';
    }
}

}  // namespace

struct CatalystSink::Impl {
  std::vector<Pipeline> pipelines;
  InsituConfig cfg;
  std::filesystem::path out;
  std::filesystem::path run_dir;
  std::filesystem::path helper_dir;
  std::function<void(const std::string&)> warn, detail;

  vtkSmartPointer<vtkCPProcessor> processor;
  std::vector<vtkSmartPointer<vtkCPPythonScriptV2Pipeline>> scripts;
  std::vector<int> failures;
  std::vector<bool> rendering;  // the pipeline draws pictures: runs every render_every-th call only
  std::vector<bool> active;     // not switched off after failures
  vtkSmartPointer<vtkCPDataDescription> description;
  vtkSmartPointer<OutputCapture> capture;
  double seconds = 0;
  double end_seconds = 0;
  std::vector<std::string> end_notes;
  std::size_t calls = 0;
  bool initialised = false;

  // The script a traceback comes from: the last frame in one of our scripts.
  int culprit(const std::string& text) const {
    int found = -1;
    std::size_t at = 0;
    for (std::size_t k = 0; k < pipelines.size(); ++k) {
      // appended, not "\"" + path + "\"": g++ 12 warns falsely (-Wrestrict) on that
      std::string needle(1, '"');
      needle.append(pipelines[k].script.string()).push_back('"');
      const std::size_t pos = text.rfind(needle);
      if (pos != std::string::npos && (found < 0 || pos >= at)) {
        found = static_cast<int>(k);
        at = pos;
      }
    }
    return found;
  }

  void run(const StateView& s, vtkPolyData* particles, vtkImageData* bed, vtkTable* table) {
    description->SetTimeData(s.time, static_cast<vtkIdType>(s.step));
    description->SetForceOutput(true);
    description->GetInputDescriptionByName("particles")->SetGrid(particles);
    description->GetInputDescriptionByName("bed")->SetGrid(bed);
    description->GetInputDescriptionByName("diagnostics")->SetGrid(table);
    const bool first = calls == 0;
    // images every render_every-th call, the first included; the other pipelines every call
    const bool render_due = calls % static_cast<std::size_t>(std::max(1, cfg.render_every)) == 0;
    processor->RemoveAllPipelines();
    bool any = false;
    for (std::size_t k = 0; k < scripts.size(); ++k)
      if (active[k] && (render_due || !rendering[k])) {
        processor->AddPipeline(scripts[k]);
        any = true;
      }
    if (!any) return;
    // ParaView's import of a script on the first call warns that the channels' time
    // "is not after the last": harmless, and only then, so warnings are held back once
    const auto verbosity = vtkLogger::GetCurrentVerbosityCutoff();
    if (first) vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_ERROR);
    capture->Start();
    int ok = 0;
    {
      const KeepStopHandlers keep;
      ok = processor->CoProcess(description);
    }
    const std::string text = capture->Stop();
    if (first) vtkLogger::SetStderrVerbosity(verbosity);
    if (ok) return;
    const int k = culprit(text);
    const std::string who = k >= 0 ? pipelines[static_cast<std::size_t>(k)].script.string() : std::string("a pipeline");
    const std::string why = python_error_summary(text);
    if (detail) detail(who + " output:\n" + text);
    if (first) throw InsituError("pipeline " + who + " failed to load: " + why);
    std::ostringstream msg;
    msg << "warning: pipeline " << (k >= 0 ? pipelines[static_cast<std::size_t>(k)].name : who) << " failed at step "
        << s.step << " (t = " << s.time << " s): " << why;
    if (k >= 0 && ++failures[static_cast<std::size_t>(k)] >= kMaxFailures) {
      active[static_cast<std::size_t>(k)] = false;
      msg << "; switched off after " << kMaxFailures << " failures";
    }
    if (warn) warn(msg.str());
  }
};

CatalystSink::CatalystSink(std::vector<Pipeline> pipelines, const InsituConfig& cfg, std::filesystem::path output_dir,
                           std::filesystem::path run_dir, std::filesystem::path helper_dir,
                           std::function<void(const std::string&)> warn, std::function<void(const std::string&)> detail)
    : impl_(std::make_unique<Impl>()) {
  impl_->pipelines = std::move(pipelines);
  impl_->cfg = cfg;
  impl_->out = std::move(output_dir);
  impl_->run_dir = std::move(run_dir);
  impl_->helper_dir = std::move(helper_dir);
  impl_->warn = std::move(warn);
  impl_->detail = std::move(detail);
}

CatalystSink::~CatalystSink() {
  if (!impl_->initialised) return;
  impl_->processor->RemoveAllPipelines();
  for (auto& script : impl_->scripts) impl_->processor->AddPipeline(script);
  impl_->processor->Finalize();
  vtkOutputWindow::SetInstance(nullptr);
}

void CatalystSink::begin(const StateView& s) {
  Impl& m = *impl_;
  std::filesystem::create_directories(m.out);
  // settings the pipelines read (the Catalyst 2 "args" need the Conduit API, which
  // Debian does not package)
  set_env("DEBRISFLOW_INSITU_DIR", std::filesystem::absolute(m.out).string());
  set_env("DEBRISFLOW_IMAGE_SIZE", std::to_string(m.cfg.image_size[0]) + "x" + std::to_string(m.cfg.image_size[1]));
  set_env("DEBRISFLOW_PARTICLE_EXTRACT_EVERY", std::to_string(m.cfg.particle_extract_every));
  set_env("DEBRISFLOW_DIMENSION", std::to_string(s.dimension));
  std::ostringstream dp;
  dp << s.dp;
  set_env("DEBRISFLOW_DP", dp.str());
  set_env("DEBRISFLOW_WINDOW", pair_text(m.cfg.window));
  std::ostringstream exaggeration;
  exaggeration << m.cfg.vertical_exaggeration;
  set_env("DEBRISFLOW_VERTICAL_EXAGGERATION", exaggeration.str());
  set_env("DEBRISFLOW_EROSION_RANGE", pair_text(m.cfg.erosion_range));
  set_env("DEBRISFLOW_LAMBDA_RANGE", pair_text(m.cfg.lambda_range));
  set_env("DEBRISFLOW_RUN_DIR", std::filesystem::absolute(m.run_dir).string());
  set_env("DEBRISFLOW_MOVIE", m.cfg.movie ? "1" : "0");
  set_env("DEBRISFLOW_SUMMARY", m.cfg.summary ? "1" : "0");
  set_env("DEBRISFLOW_GAUGE_DATA", m.cfg.gauge_data);

  m.capture = vtkSmartPointer<OutputCapture>::New();
  vtkOutputWindow::SetInstance(m.capture);
  m.processor = vtkSmartPointer<vtkCPProcessor>::New();
  const KeepStopHandlers keep;  // over the start and the scripts' loading below
  m.capture->Start();
  const int ok = m.processor->Initialize(std::filesystem::absolute(m.out).c_str());
  const std::string init_text = m.capture->Stop();
  if (!ok) throw InsituError("ParaView Catalyst could not start: " + python_error_summary(init_text));
  m.initialised = true;
  vtkPythonInterpreter::PrependPythonPath(m.helper_dir.c_str());

  m.description = vtkSmartPointer<vtkCPDataDescription>::New();
  for (const char* channel : {"particles", "bed", "diagnostics"}) m.description->AddInput(channel);
  for (const auto& p : m.pipelines) {
    auto script = vtkSmartPointer<vtkCPPythonScriptV2Pipeline>::New();
    m.capture->Start();
    const bool prepared = script->Initialize(p.script.c_str());
    const std::string text = m.capture->Stop();
    if (!prepared)
      throw InsituError("pipeline " + p.script.string() + " failed to load: " + python_error_summary(text));
    m.scripts.push_back(script);
    m.rendering.push_back(rendering(p) != Rendering::none);
  }
  m.failures.assign(m.scripts.size(), 0);
  m.active.assign(m.scripts.size(), true);
}

void CatalystSink::write(const StateView& s) {
  const auto t0 = std::chrono::steady_clock::now();
  auto particles = vtk::make_polydata(s);
  auto bed = make_bed(s);
  auto table = make_table(s);
  impl_->run(s, particles, bed, table);
  impl_->seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++impl_->calls;
}

void CatalystSink::end(const StateView& s) {
  Impl& m = *impl_;
  if (!m.initialised || m.calls == 0) return;
  const auto t0 = std::chrono::steady_clock::now();
  const std::filesystem::path bed = m.out / "bed_final.csv";
  if (s.bed.dims[0] > 0) write_bed(s, bed);
  if (m.cfg.movie || m.cfg.summary) {
    const std::filesystem::path notes = m.out / "finish.txt";
    std::error_code ec;
    std::filesystem::remove(notes, ec);
    m.capture->Start();
    vtkPythonInterpreter::RunSimpleString("import debrisflow_finish\ndebrisflow_finish.main()\n");
    const std::string text = m.capture->Stop();
    std::ifstream in(notes);
    std::string line;
    bool any = false;
    while (std::getline(in, line))
      if (!line.empty()) {
        m.end_notes.push_back(line);
        any = true;
      }
    if (!any) {
      m.end_notes.push_back("warning: the movies and the summary figure failed: " + python_error_summary(text));
      if (m.detail) m.detail("debrisflow_finish output:\n" + text);
    }
  }
  m.end_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double CatalystSink::seconds() const { return impl_->seconds; }
std::size_t CatalystSink::calls() const { return impl_->calls; }
double CatalystSink::end_seconds() const { return impl_->end_seconds; }
std::vector<std::string> CatalystSink::end_notes() const { return impl_->end_notes; }

}  // namespace df::catalyst
