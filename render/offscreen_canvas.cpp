#include "render/offscreen_canvas.hpp"

#include <unistd.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkWindowToImageFilter.h>

#include <stdexcept>
#include <string>

namespace sphwall::render {

OffscreenCanvas::OffscreenCanvas(ImageSize size)
    : size_(size), context_(size), window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()) {
  // The context is ours and already current: VTK only has to draw into it.
  window_->SetSize(size.width, size.height);
  window_->SetOwnContext(false);
  window_->SetIsCurrent(true);
  window_->SetReadyForRendering(true);
  window_->SetOffScreenRendering(1);
  // No multisampling: images are the same from run to run and compare against baselines.
  window_->SetMultiSamples(0);
}

OffscreenCanvas::~OffscreenCanvas() { window_->Finalize(); }

void OffscreenCanvas::save_png(const std::filesystem::path& png) {
  window_->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window_);
  capture->ReadFrontBufferOff();  // the buffer just drawn, before any swap
  capture->Update();

  std::filesystem::path partial = png;
  partial += ".tmp-" + std::to_string(::getpid());
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(partial.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::is_regular_file(partial)) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw std::runtime_error("cannot write " + png.string());
  }
  std::filesystem::rename(partial, png);
}

}  // namespace sphwall::render
