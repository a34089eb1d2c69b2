#include "hwmodel/error_metrics.h"

#include <cmath>
#include <limits>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

#include "core/atomic_file.h"
#include "core/metrics.h"
#include <psplat/scene.h>
#include "model/error.h"

namespace psplat::hw {

ErrorMetrics measureError(const SimulationResult& r) { return measureError(r.model, r.reference, r.vanished.size()); }

ErrorMetrics measureError(const std::vector<double>& model, const std::vector<double>& reference,
                          std::size_t vanishedSplats) {
  ErrorMetrics m;
  const metrics::ImageErrors e = metrics::compareImages(model, reference);
  m.maxAbsError = e.maxAbs;
  m.rmsError = e.rmse;
  m.psnrDb = e.psnrDb;
  m.vanishedSplats = vanishedSplats;
  return m;
}

ErrorMetrics stoppedError(double stoppedAtLsb8) {
  ErrorMetrics m;
  m.maxAbsError = stoppedAtLsb8 / 255.0;
  m.rmsError = m.psnrDb = std::numeric_limits<double>::quiet_NaN();
  m.partial = true;
  return m;
}

void writeErrorExr(const std::string& path, const SimulationResult& r) {
  std::vector<float> error(r.model.size());
  for (std::size_t i = 0; i < error.size(); ++i) error[i] = float(r.model[i] - r.reference[i]);
  writeFileAtomically(path, [&](const std::string& temporary) {
    try {
      Imf::Header header(int(r.width), int(r.height));
      const char* names[4] = {"R", "G", "B", "A"};
      Imf::FrameBuffer frame;
      for (int c = 0; c < 4; ++c) {
        header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
        frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(error.data() + c), 4 * sizeof(float),
                                          4 * sizeof(float) * r.width));
      }
      Imf::OutputFile file(temporary.c_str(), header);
      file.setFrameBuffer(frame);
      file.writePixels(int(r.height));
    } catch (const std::exception& e) {
      throw Error("cannot write the error image " + path + ": " + e.what());
    }
  });
}

}  // namespace psplat::hw
