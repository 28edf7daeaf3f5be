#include "wltcl/ui/window/intensity_histogram.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace wltcl::ui {

IntensityHistogram::IntensityHistogram(QWidget* parent) : QWidget(parent) { setMinimumHeight(60); }

void IntensityHistogram::setIntensities(const std::vector<float>& intensities) {
    bins_.fill(0);
    for (const float value : intensities) {
        const int bin = std::clamp(static_cast<int>(value / 8.0f), 0, 31);
        ++bins_[static_cast<std::size_t>(bin)];
    }
    update();
}

void IntensityHistogram::setThreshold(double threshold) {
    threshold_ = threshold;
    update();
}

void IntensityHistogram::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), palette().base());
    const int highest = std::max(1, *std::max_element(bins_.begin(), bins_.end()));
    const double barWidth = width() / 32.0;
    // A logarithmic height: a few hundred board points next to thousands of ground points.
    const double scale = (height() - 4) / std::log1p(static_cast<double>(highest));
    for (int bin = 0; bin < 32; ++bin) {
        const double barHeight = std::log1p(static_cast<double>(bins_[static_cast<std::size_t>(bin)])) * scale;
        const bool bright = (bin + 1) * 8 > threshold_ && threshold_ > 0.0;
        painter.fillRect(QRectF(bin * barWidth + 1, height() - barHeight, barWidth - 2, barHeight),
                         bright ? QColor(230, 60, 200) : QColor(120, 130, 150));
    }
    if (threshold_ > 0.0) {
        painter.setPen(QPen(QColor(250, 200, 20), 2));
        const double x = threshold_ / 256.0 * width();
        painter.drawLine(QPointF(x, 0), QPointF(x, height()));
    }
}

}  // namespace wltcl::ui
