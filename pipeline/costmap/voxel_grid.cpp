#include "pipeline/costmap/voxel_grid.hpp"

#include <stdexcept>
#include <string>

namespace ob::costmap {

namespace {

//! Bits z and z + 16 of a column.
constexpr std::uint32_t fullMask(unsigned int z) {
  return (std::uint32_t{1} << z << 16) | (std::uint32_t{1} << z);
}

}  // namespace

VoxelGrid::VoxelGrid(unsigned int size_x, unsigned int size_y, unsigned int size_z) {
  resize(size_x, size_y, size_z);
}

void VoxelGrid::resize(unsigned int size_x, unsigned int size_y, unsigned int size_z) {
  if (size_z > kMaxSizeZ) {
    throw std::invalid_argument("VoxelGrid: at most 16 z voxels, got " + std::to_string(size_z));
  }
  size_x_ = size_x;
  size_y_ = size_y;
  size_z_ = size_z;
  data_.assign(static_cast<std::size_t>(size_x) * size_y, kUnknownColumn);
}

void VoxelGrid::reset() { std::fill(data_.begin(), data_.end(), kUnknownColumn); }

void VoxelGrid::markVoxel(unsigned int x, unsigned int y, unsigned int z) {
  if (x >= size_x_ || y >= size_y_ || z >= size_z_) return;
  data_[y * size_x_ + x] |= fullMask(z);
}

bool VoxelGrid::markVoxelInMap(unsigned int x, unsigned int y, unsigned int z,
                               unsigned int marked_threshold) {
  if (x >= size_x_ || y >= size_y_ || z >= size_z_) return false;
  std::uint32_t& col = data_[y * size_x_ + x];
  col |= fullMask(z);
  return !bitsBelowThreshold(col >> 16, marked_threshold);
}

void VoxelGrid::clearVoxel(unsigned int x, unsigned int y, unsigned int z) {
  if (x >= size_x_ || y >= size_y_ || z >= size_z_) return;
  data_[y * size_x_ + x] &= ~fullMask(z);
}

VoxelStatus VoxelGrid::getVoxel(unsigned int x, unsigned int y, unsigned int z) const {
  if (x >= size_x_ || y >= size_y_ || z >= size_z_) return VoxelStatus::UNKNOWN;
  const unsigned int bits = numBits(data_[y * size_x_ + x] & fullMask(z));
  // marked: both bits, unknown: the low bit only, free: neither
  if (bits >= 2) return VoxelStatus::MARKED;
  return bits == 1 ? VoxelStatus::UNKNOWN : VoxelStatus::FREE;
}

VoxelStatus VoxelGrid::getVoxelColumn(unsigned int x, unsigned int y, unsigned int unknown_threshold,
                                      unsigned int marked_threshold) const {
  if (x >= size_x_ || y >= size_y_) return VoxelStatus::UNKNOWN;
  const std::uint32_t col = data_[y * size_x_ + x];
  const unsigned int unknown_bits = static_cast<std::uint16_t>(col >> 16) ^ static_cast<std::uint16_t>(col);
  const unsigned int marked_bits = col >> 16;
  if (!bitsBelowThreshold(marked_bits, marked_threshold)) return VoxelStatus::MARKED;
  if (!bitsBelowThreshold(unknown_bits, unknown_threshold)) return VoxelStatus::UNKNOWN;
  return VoxelStatus::FREE;
}

bool VoxelGrid::inBounds(double x0, double y0, double z0, double x1, double y1, double z1) const {
  return x0 < size_x_ && y0 < size_y_ && z0 < size_z_ && x1 < size_x_ && y1 < size_y_ && z1 < size_z_;
}

void VoxelGrid::markVoxelLine(double x0, double y0, double z0, double x1, double y1, double z1,
                              unsigned int max_length) {
  if (!inBounds(x0, y0, z0, x1, y1, z1)) return;
  std::uint32_t* data = data_.data();
  raytraceLine([data](unsigned int offset, unsigned int z_mask) { data[offset] |= z_mask; }, x0, y0, z0, x1,
               y1, z1, max_length);
}

void VoxelGrid::clearVoxelLine(double x0, double y0, double z0, double x1, double y1, double z1,
                               unsigned int max_length, unsigned int min_length) {
  if (!inBounds(x0, y0, z0, x1, y1, z1)) return;
  std::uint32_t* data = data_.data();
  raytraceLine([data](unsigned int offset, unsigned int z_mask) { data[offset] &= ~z_mask; }, x0, y0, z0, x1,
               y1, z1, max_length, min_length);
}

void VoxelGrid::clearVoxelLineInMap(double x0, double y0, double z0, double x1, double y1, double z1,
                                    std::uint8_t* map_2d, unsigned int unknown_threshold,
                                    unsigned int mark_threshold, std::uint8_t free_cost,
                                    std::uint8_t unknown_cost, unsigned int max_length,
                                    unsigned int min_length) {
  if (map_2d == nullptr) {
    clearVoxelLine(x0, y0, z0, x1, y1, z1, max_length, min_length);
    return;
  }
  if (!inBounds(x0, y0, z0, x1, y1, z1)) return;
  std::uint32_t* data = data_.data();
  auto clear_in_map = [=](unsigned int offset, unsigned int z_mask) {
    std::uint32_t& col = data[offset];
    col &= ~z_mask;
    const unsigned int unknown_bits = static_cast<std::uint16_t>(col >> 16) ^ static_cast<std::uint16_t>(col);
    const unsigned int marked_bits = col >> 16;
    if (bitsBelowThreshold(marked_bits, mark_threshold)) {
      map_2d[offset] = bitsBelowThreshold(unknown_bits, unknown_threshold) ? free_cost : unknown_cost;
    }
  };
  raytraceLine(clear_in_map, x0, y0, z0, x1, y1, z1, max_length, min_length);
}

unsigned int VoxelGrid::numBits(unsigned int n) {
  // Bits summed in pairs, nibbles, bytes, then the four bytes: no branch, where Nav2's loop of
  // n &= n - 1 takes one (mispredicted at its end) per bit. A clearing ray asks this of every
  // voxel it passes, whose column's unknown bits are often most of its 16.
  n = n - ((n >> 1) & 0x55555555U);
  n = (n & 0x33333333U) + ((n >> 2) & 0x33333333U);
  n = (n + (n >> 4)) & 0x0F0F0F0FU;
  return (n * 0x01010101U) >> 24;
}

bool VoxelGrid::bitsBelowThreshold(unsigned int n, unsigned int bit_threshold) {
  return numBits(n) <= bit_threshold;
}

}  // namespace ob::costmap
