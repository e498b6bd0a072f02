#pragma once

#include <array>
#include <string>
#include <vector>

#include "rayset/capture/picture_sequence.h"
#include "rayset/capture/rectified_view.h"
#include "rayset/capture/rig.h"
#include "rayset/capture/rig_files.h"

namespace rayset::capture {

// Section 6.5.2: the thesis's synchronisation. A named event (the ball touching the bat) and,
// for each camera, the frame nearest it; a half frame names the second field of an interlaced
// frame.
struct SyncEvent {
  std::array<int, 2> grid = {0, 0};
  double frame = 0;
};

// Parses the command line's "CxR:FRAME,CxR:FRAME,..." (column x row, e.g. "0x0:12,1x0:14.5").
// Throws InputError naming the item that is malformed.
std::vector<SyncEvent> ParseSyncEvents(const std::string& text);

// Offsets from one event seen by every camera: camera i's event picture was taken at
// frame_i / fps + offset_i = T, and the offsets average to 0. Throws InputError when a camera
// has no event or two, or an event names a cell outside the rig.
RigSync SyncFromEvent(const Rig& rig, const std::vector<SyncEvent>& events);

struct PictureSyncOptions {
  // The largest offset searched between two neighbouring cameras (seconds).
  double max_offset_s = 4;
  // Pictures analysed per camera, from the first (bounds the memory whatever the length).
  int max_pictures = 900;
  // Two cameras must share at least this share of their analysed pictures at a tested shift.
  double min_overlap = 0.25;
  // Grey levels by which a pixel must differ from the static background to count as moving.
  double motion_threshold = 8;
  // A pair counts only when its profiles correlate at least this well at the best shift.
  double min_correlation = 0.5;

  void Check() const;
};

// Offsets of one pair of neighbours: picture k of camera b shows what camera a shows in its
// picture k + shift_pictures, with that correlation; shift_pictures is (o_b − o_a) · rate.
struct PairSync {
  int camera_a = 0;
  int camera_b = 0;
  double shift_pictures = 0;
  double correlation = 0;
  bool used = false;
};

struct PictureSyncResult {
  RigSync sync;
  std::vector<PairSync> pairs;
  double residual_pictures = 0;  // RMS of the pairs' misfit to the offsets
};

// Synchronisation from the pictures alone (epipolar profile alignment, after Caspi and Irani's
// sequence-to-sequence alignment with the epipolar geometry known): after rectification a
// scene point has the same row in horizontally adjacent cameras and the same column in
// vertically adjacent ones, so the rows (columns) a moving object covers, and how much, agree
// between the two whenever they show the same instant. Each camera's pictures are reduced to a
// motion profile per row and per column (how many pixels differ from its MedianPicture, inside
// the part every camera sees), the profiles of neighbours are aligned in time by normalised
// correlation — whole pictures by search over ±max_offset_s, then a fraction of a picture by
// sampling both profiles linearly in time at ±shift/2 — and the offsets are the least-squares
// fit to all pairs with mean 0. Throws InputError when some camera cannot be linked to the
// others by a pair with moving content (the message asks for --sync-event).
PictureSyncResult SyncFromPictures(const Rig& rig, std::vector<PictureSequence>& pictures,
                                   const std::vector<RectificationMap>& maps,
                                   const PictureSyncOptions& options);

}  // namespace rayset::capture
