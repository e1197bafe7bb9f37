#pragma once
// Accumulated linear RGB per pixel of a window of the frame (the whole frame, or a crop whose
// top-left pixel is (originX, originY)); pixels are addressed in frame coordinates. Workers
// write disjoint pixels (one tile each); readers look only at tiles reported done, so no pixel
// is read while it is written.
#include "patchwork/io/ImageFile.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace render {

class Film {
public:
    Film() = default;
    Film(int width, int height, int originX = 0, int originY = 0)
        : m_width(width), m_height(height), m_originX(originX), m_originY(originY),
          m_sum(size_t(width) * height, glm::vec3(0.0f)),
          m_count(size_t(width) * height, 0), m_preview(size_t(width) * height, glm::vec3(0.0f)) {}

    int width() const { return m_width; }
    int height() const { return m_height; }
    int originX() const { return m_originX; }
    int originY() const { return m_originY; }
    void add(int x, int y, const glm::vec3& c) {
        m_sum[index(x, y)] += c;
        ++m_count[index(x, y)];
    }
    void setPreview(int x, int y, const glm::vec3& c) { m_preview[index(x, y)] = c; }
    // The mean of the samples so far, or the coarse preview before the first full pass.
    glm::vec3 pixel(int x, int y) const {
        const size_t i = index(x, y);
        return m_count[i] ? m_sum[i] / float(m_count[i]) : m_preview[i];
    }
    uint32_t samples(int x, int y) const { return m_count[index(x, y)]; }

private:
    size_t index(int x, int y) const { return size_t(y - m_originY) * m_width + (x - m_originX); }
    int m_width = 0, m_height = 0, m_originX = 0, m_originY = 0;
    std::vector<glm::vec3> m_sum;
    std::vector<uint32_t> m_count;
    std::vector<glm::vec3> m_preview;
};

// The film's current pixels as an image for io (linear RGB, top row first; a crop's own).
inline io::RgbImage toImage(const Film& film) {
    io::RgbImage image{film.width(), film.height(), {}};
    image.linear.reserve(size_t(film.width()) * film.height() * 3);
    for (int y = film.originY(); y < film.originY() + film.height(); ++y)
        for (int x = film.originX(); x < film.originX() + film.width(); ++x) {
            const glm::vec3 c = film.pixel(x, y);
            image.linear.insert(image.linear.end(), {c.x, c.y, c.z});
        }
    return image;
}

} // namespace render
