#pragma once

#include <QWidget>

#include <array>
#include <vector>

namespace wltcl::ui {

// The RSSI histogram of the points a selection holds (32 bins over 0..255), with the intensity
// threshold drawn as a line: the bright board points stand apart from the ground's.
class IntensityHistogram : public QWidget {
    Q_OBJECT
public:
    explicit IntensityHistogram(QWidget* parent = nullptr);

    void setIntensities(const std::vector<float>& intensities);
    void setThreshold(double threshold);
    int binCount(int bin) const { return bins_.at(static_cast<std::size_t>(bin)); }
    QSize sizeHint() const override { return {260, 90}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::array<int, 32> bins_{};
    double threshold_ = 0.0;
};

}  // namespace wltcl::ui
