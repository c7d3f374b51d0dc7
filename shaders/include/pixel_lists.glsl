// The pixel-list buffer of the compaction (layout at kMaxPixelLists in shared.h). The including
// shader defines PIXEL_LISTS_BINDING. A list holds at most one entry per pixel, so its capacity
// is width * height.
layout(std430, set = 0, binding = PIXEL_LISTS_BINDING) buffer PixelLists {
  uvec4 list_records[kMaxPixelLists];  // x = workgroups to dispatch, y = z = 1, w = count
  uint list_pixels[];
};

void appendPixel(int list, ivec2 pixel, ivec2 size) {
  uint n = atomicAdd(list_records[list].w, 1u);
  // Exactly one appender sees each multiple of the group size: x ends as ceil(count / group).
  if (n % uint(kListGroupSize) == 0u) atomicAdd(list_records[list].x, 1u);
  list_pixels[uint(list) * uint(size.x * size.y) + n] = uint(pixel.y * size.x + pixel.x);
}

// The pixel of this invocation in a dispatch over `list`; false past the list's end.
bool listedPixel(int list, ivec2 size, out ivec2 pixel) {
  uint index = gl_WorkGroupID.x * uint(kListGroupSize) + gl_LocalInvocationIndex;
  pixel = ivec2(0);
  if (index >= list_records[list].w) return false;
  uint packed = list_pixels[uint(list) * uint(size.x * size.y) + index];
  pixel = ivec2(int(packed % uint(size.x)), int(packed / uint(size.x)));
  return true;
}
