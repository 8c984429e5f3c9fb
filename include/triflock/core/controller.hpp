// The per-UAV flocking controller: grid making, cost estimation, EPBHA,
// formation keeping and leader-to-follower messaging (docs/algorithm.md).
//
// A controller is a pure step function over its own state, in the style of an
// on-board flight controller:
//   ControllerStep(params, state, input, output)
// `params` never changes during a flight; `state` is the only memory (a few
// hundred bytes, no pointers into it are kept); `input` carries this tick's
// position estimate, the six proximity readings and the received messages.
// No heap, no exceptions, no I/O, no clock, no globals.
#pragma once

#include <cstddef>
#include <cstdint>

#include "triflock/core/formation.hpp"
#include "triflock/core/message.hpp"
#include "triflock/core/types.hpp"

namespace triflock::core {

// What a UAV is doing, as written in trajectory.csv.
enum class Mode : std::uint8_t {
  kCruise = 0,       // free-space cost descent
  kAvoidEasy = 1,    // single-sided obstacle: side-step / follow along it
  kAvoidMedium = 2,  // partition (Pi / Gamma): pass over it
  kAvoidHard = 3,    // one-side-open box: back out diagonally
  kWait = 4,         // follower at its slot with no new message: hover
  kBoost = 5,        // follower catching up at boosted speed
  kLayered = 6,      // in a narrow passage, on this UAV's altitude layer
  kDone = 7,         // goal reached, holding
  kFailed = 8,       // the UAV has failed: it lands and stays (set by the simulator)
};
inline constexpr int kModeCount = 9;
// the modes' names (index = Mode), as trajectory.csv and events.jsonl write them
inline constexpr const char* kModeNames[kModeCount] = {"cruise", "avoid_easy", "avoid_medium", "avoid_hard", "wait",
                                                       "boost",  "layered",    "done",         "failed"};
constexpr const char* ModeName(Mode mode) {
  const int k = static_cast<int>(mode);
  TRIFLOCK_ASSERT(k < kModeCount);
  return k < kModeCount ? kModeNames[k] : kModeNames[0];
}

// Search plane of the planner (the paper's 3D-to-two-planes split).
// kXZ: the out-of-plane fallback of a fixed goal whose YZ search makes no progress
enum class Phase : std::uint8_t { kXY = 0, kYZ = 1, kXZ = 2 };

// Sensor reading meaning "nothing inside the cone within range".
inline constexpr Real kNoReading = -1.0f;

struct SensorReadings {
  // m, distance from the UAV centre to the nearest obstacle point inside each
  // cone (index = Dir), or kNoReading. NaN readings are treated as nothing and
  // counted as faults.
  Real range_m[kDirCount] = {kNoReading, kNoReading, kNoReading,
                               kNoReading, kNoReading, kNoReading};
};

// The leader's trail (docs/algorithm.md §12): the positions a follower received
// from the UAV it follows, places that UAV flew through, kept as a loop-free
// path (a new position close to an older one cuts the loop between them) in a
// bounded ring. Lives in the caller's ControllerWorkspace; positions are
// stored in kTrailUnitM units relative to `anchor` (the first one recorded).
inline constexpr int kTrailPoints = 64;
inline constexpr Real kTrailUnitM = 1.0f / 32.0f;
struct Trail {
  float anchor[3] = {0, 0, 0};           // m, world frame
  std::int16_t point[kTrailPoints][3] = {};  // kTrailUnitM units from the anchor; ring
  std::uint16_t head = 0;                // ring slot of the next position
  std::uint16_t count = 0;               // positions held, oldest first (at most kTrailPoints)
  std::int16_t cursor = -1;              // while retracing: the position flown to (0 = oldest); -1: not
  std::int16_t blocked = 0;              // decisions since the retrace last reached a position
  float engaged_m = 0.0f;                // m, Manhattan distance to the slot when the retrace began
  bool anchored = false;
  bool retraced = false;                 // retraced to its end: not again until the leader lays more
  bool final_retraced = false;           // retraced after the dissolve: not again
};

// A UAV with a fixed goal whose XY search is blocked whole at its held
// altitude (boundary following met the arena's faces on both sides) tries the
// lowest, then the highest altitude it can fly at (docs/algorithm.md §12).
struct LayerSearch {
  std::int32_t waypoint = -1;  // the goal the flags are for (the waypoint index; -2: after the dissolve)
  bool face_met = false;       // following has met an arena face at this altitude
  std::int8_t face = -1;       // the heading (Dir) that met it
  bool lowest_tried = false;
  bool highest_tried = false;
};

// A move the in-flight reflex turned back stays blocked for a while
// (docs/algorithm.md §12): without memory it is blocked for one decision, and
// a move the sensors see free but the reflex turns back every time (another
// UAV in a blind spot beside) is retried until the stall rule ends it.
//
// A move turned back twice at the same place stays blocked there for
// kReflexPlaceS seconds after the last time, in a few places (the oldest
// replaced): a thin leg across a cube diagonal, which no cone sees until it
// is touched, would otherwise be touched each time the UAV comes back to the
// place. (Once is not enough: a UAV passing by turns a move back once, and a
// place blocked for a minute for it keeps a follower out of a corridor.)
inline constexpr int kReflexPlaces = 3;
struct ReflexMemory {
  std::int8_t dir = -1;        // the direction (Dir) turned back
  std::int16_t decisions = 0;  // decisions it stays blocked
  std::uint8_t oldest = 0;     // the place replaced next
  std::uint8_t once[kReflexPlaces] = {};  // bit d: a move in Dir d was turned back at place k; 0: a free slot
  std::uint8_t dirs[kReflexPlaces] = {};  // bit d: ... twice or more: blocked there
  // the coordinate the UAV returned to, in lattice steps (world frame, 16 bits
  // wrapped: places 6.5 km apart at 0.1 m would be one)
  std::int16_t place[kReflexPlaces][3] = {};
  float until_s[kReflexPlaces] = {};  // s, when the place is forgotten
};

// The planning map (docs/algorithm.md §12): a UAV that plans for itself and
// whose reactive rules have stalled records the cells its sensors see
// occupied on a coarse grid over the arena and descends a breadth-first
// distance field from its goal (free-space assumption: a cell not seen
// occupied is free), a few hundred cells of search a decision. The cells, the
// search queue and the ring of marks (oldest forgotten) live in `words`,
// caller-owned 16-bit words; this header is the rest. Both are handed over on
// first need (ControllerOutput::wants_map, PlanMapLink).
struct PlanMap {
  std::uint16_t* words = nullptr;  // caller-owned, 4-byte aligned, zeroed when handed over; null: not yet
  std::uint32_t word_count = 0;
  float origin[3] = {0, 0, 0};     // m, world frame: the centre of cell (0, 0, 0), on the UAV's lattice
  float cell_m = 0.0f;             // m, a cell's side (a whole number of lattice steps)
  std::uint16_t n[3] = {0, 0, 0};  // cells along x, y, z (0: not laid out yet)
  std::uint32_t visited_at = 0;    // words: where the bits of the cells flown through start
  std::uint32_t presumed_at = 0;   // words: where the bits of the cells presumed occupied (beside a plate, under a wall) start
  std::uint32_t ring_at = 0;       // words: where the ring of marked cells starts
  std::uint32_t ring_cap = 0;      // marks held at most (then the oldest is forgotten)
  std::uint32_t ring_head = 0;     // slot of the next mark
  std::uint32_t ring_count = 0;
  std::uint32_t queue_at = 0;      // words: where the search queue starts
  std::uint32_t queue_cap = 0;
  std::uint32_t queue_head = 0;    // slot of the cell expanded next (the queue is a double-ended ring)
  std::uint32_t queue_size = 0;    // cells queued
  std::uint32_t queue_near = 0;    // ... of them at the front, in the bucket of the least f = g + h
  std::uint32_t search_f = 0;      // that bucket's f, in cells
  std::int32_t search_to = -1;     // the cell the search heads for: the UAV's when it started
  bool search_wide = false;        // breadth-first (no heuristic): after an A* search overflowed its queue
  std::int32_t next = -1;          // the cell flown to (its centre), -1: choose one
  float next_centre[3] = {0, 0, 0};  // m, world frame: that cell's centre, found when it is chosen
  std::int32_t goal_cell = -1;     // the goal's cell (the nearest one), -1: not known on this grid yet
  // the cell the UAV was in at its last decision on the map, and the
  // directions (bit d: Dir d) toward which its sensors saw nothing since it
  // came into it: those neighbours are seen free already (plan_map.cpp,
  // MarkReadings); 0: none known (a new grid)
  std::int32_t free_cell = -1;
  std::uint8_t free_dirs = 0;
  std::uint32_t decisions = 0;     // decisions since the map took over
  std::uint8_t search = 0;         // kSearch* (plan_map.cpp)
  std::uint8_t tier = 0;           // 0: suspected cells count as occupied; 1: but beside the UAV; 2: marks and presumed cells; 3: only marks
  std::uint8_t failures = 0;       // searches that found no way since the map took over
  std::int16_t held = 0;           // decisions hovering before a cell flown through counts as occupied
  bool engaged = false;            // the map decides the moves
  bool whole_arena = false;        // the grid covers the whole arena (else a window round UAV and goal)
  bool proves = false;             // ... in 0.5 m cells: a failed search proves something
  bool unreachable = false;        // the goal is proved unreachable: hover
};

// Memory the caller owns and hands to one UAV's controller (docs/algorithm.md
// §12): what it needs beyond ControllerState. None (null): the paper's
// memoryless rules, exactly.
// What every UAV with a workspace keeps of the planning map before it has one.
struct PlanMapLink {
  PlanMap* plan = nullptr;      // caller-owned, with its words; null until handed over
  float goal[3] = {0, 0, 0};    // m, the goal best_m (and the map's distance field) is for
  float best_m = 0.0f;          // m, the least Manhattan distance to `goal` flown so far
  std::int16_t rest = 0;        // decisions left to the reactive rules after the map gave up
  std::int16_t since_best = 0;  // decisions since `best_m` last fell
  bool wants = false;           // asks the caller for `plan`
  std::uint8_t plate_run = 0;   // decisions in a row with a plate overhead (an opening: docs/algorithm.md §12)
  std::uint8_t plate_at = 0;    // the upward reading at the last of them, in 250ths of the range (a plate is level)
  std::int8_t probe = 0;         // the vertical probe before the map (docs/algorithm.md §12; its states: plan_map.cpp)
  std::uint8_t probe_steps = 0;  // steps of the look up
  bool probe_closed = false;     // the last probe found the face closed from floor to top
};

struct ControllerWorkspace {
  Trail trail;
  LayerSearch layers;
  ReflexMemory reflex;
  PlanMapLink map;
};

// Fixed parameters of one UAV's controller; the controller never mutates them.
struct ControllerParams {
  std::int32_t id = 0;
  // planner
  Real step_m = 0.1f;                   // lattice step d
  Real weights[3] = {4.0f, 2.0f, 2.0f};   // A, B, C of the coordinate cost
  Real accuracy_m = 0.1f;               // a goal is reached within this distance
  Real sensor_range_m = 0.5f;           // S_d: a reading at or below it is "active"
  Real clearance_m = 0.15f;             // least distance a move may leave to what a sensor sees
  Real block_distance_m = 0.39f;        // a direction whose reading is below this is blocked
  Real keep_out_m = 0.15f;              // a reading below it makes the UAV back away first
  // vehicle
  Real speed_mps = 0.5f;
  Real boost = 2.0f;                    // follower catch-up speed factor
  // formation
  std::int32_t leader = -1;              // -1: the team leader
  Vec3 slot_offset;                      // m, this UAV's slot relative to its leader
  Real spacing_m = 1.0f;                // I_d
  Real slot_tolerance_m = 0.25f;
  Real layer_offset_m = 0.0f;           // altitude offset of this UAV's layer in narrow passages
  bool relays = false;                   // true when this UAV leads followers of its own
  // mission (caller-owned storage, read only)
  const Vec3* waypoints = nullptr;       // the team's waypoints; the last is the team goal
  std::int32_t waypoint_count = 0;
  bool has_individual_goal = false;
  Vec3 individual_goal;
  Real depart_time_s = 0.0f;            // team leader: hover until then (followers assemble)
  Real dissolve_repeat_s = 1.0f;        // dissolve beacon period after the team goal
  // the team's formation plan (caller-owned, read only), for repairing the
  // tree: entry k is UAV team_first + k, and so are the leaders it names
  // (links[0].leader = -1: the team's first UAV leads it)
  const FormationLink* links = nullptr;  // count entries
  const Vec3* team_slots = nullptr;      // m, every team member's slot relative to the team's first UAV
  std::int32_t count = 0;                // UAVs in the team
  std::int32_t team_first = 0;           // id of the team's first UAV
  Real heartbeat_s = 0.5f;              // a leader's alive beacon when it has sent nothing else
  Real failure_timeout_s = 3.0f;        // silence after which a follower deems its leader failed
  // planning with memory (docs/algorithm.md §12): this UAV's workspace, owned
  // by the caller and written by the controller (null: memoryless)
  ControllerWorkspace* workspace = nullptr;
  // beacons (docs/algorithm.md §12): a move that would end nearer than this to
  // a neighbour's beacon (its position or the way to its target) and nearer
  // than it is now is blocked; 0: no beacon rule
  Real separation_m = 0.0f;
  // the arena's faces (a UAV knows the room it flies in): m, world frame
  Vec3 arena_min{-1e9f, -1e9f, -1e9f};
  Vec3 arena_max{1e9f, 1e9f, 1e9f};
};

// EPBHA maneuver in progress.
enum class Maneuver : std::uint8_t {
  kNone = 0,
  kFollow = 1,   // Bug-style boundary following until closer than the hit point
  kClimb = 2,    // medium: leave the plane until the way ahead is clear
  kCross = 3,    // medium: cross above the obstacle
  kBackOut = 4,  // hard: back out diagonally until clear
};

// A position as a message carries it (floats): widened to doubles exactly.
struct Position3f {
  float x = 0.0f, y = 0.0f, z = 0.0f;
  Vec3 ToVec3() const { return {x, y, z}; }
};

// The whole memory of one controller (O(1), no pointers). Fields are ordered by size and the flags are
// single bits, so a swarm of a million keeps 224 bytes a UAV (no padding
// between fields); the grouping comments say what belongs together.
struct ControllerState {
  // --- 8-byte fields
  Vec3 target;                  // m, current commanded lattice coordinate
  Vec3 origin;                  // m, the coordinate the current move started from
  Vec3 hit_point;               // EPBHA: m, where the current follow began
  Vec3 loop_mark;               // EPBHA: m, Brent cycle detection: the remembered coordinate
  Real last_heard_s = 0.0f;    // formation: when the leader was last heard
  Real next_heartbeat_s = 0.0f;
  Real hold_z = 0.0f;          // phase-held: m, XY-phase altitude
  Real hold_x = 0.0f;          // phase-held: m, YZ-phase x (XZ phase: its y)
  Real climb_min_z = 0.0f;     // EPBHA: m, a climb goes at least this high (above a box's lid)
  Real best_cost = 0.0f;       // EPBHA: lowest goal cost seen for the current goal
  Real next_beacon_s = 0.0f;   // messaging: when the dissolve is repeated next
  // --- 4-byte fields
  Position3f leader_position;   // follower: m, last position received from the leader
  std::int32_t waypoint = 0;    // team leader: index of the current waypoint
  std::int32_t leader = -1;     // formation: the UAV this one follows now
  std::uint32_t repairs = 0;    // formation: times this UAV re-attached or was promoted
  std::uint32_t leader_sequence = 0;  // follower: sequence of the last position taken
  std::int32_t loop_power = 1;  // EPBHA: steps until the loop mark moves on (doubles)
  std::int32_t loop_steps = 0;
  std::int32_t stall = 0;       // EPBHA: decisions without improving best_cost
  std::uint32_t sequence = 0;   // messaging: sequence number of the next message
  std::uint32_t nan_readings = 0;  // faults: readings that were not a number
  // --- 2-byte fields
  std::int16_t commit = 0;      // EPBHA: steps to keep the current heading
  std::int16_t counter = 0;     // EPBHA: steps in the current maneuver
  std::int16_t narrow_exit = 0; // decisions since the narrow passage was left
  std::int16_t hold_ticks = 0;  // ticks to hover after an aborted move (deterministic back-off)
  std::int16_t pre_turn = 0;    // follow: steps to go on before turning round a lost corner
  std::int16_t seek = 0;        // follow: steps left looking for the obstacle after a corner
  // --- 1-byte fields
  Mode mode = Mode::kWait;
  Phase phase = Phase::kXY;
  Maneuver maneuver = Maneuver::kNone;
  Mode maneuver_mode = Mode::kAvoidEasy;  // obstacle class that started the maneuver
  Dir heading = Dir::kFront;    // follow / cross direction
  Dir blocked = Dir::kFront;    // the goal direction that was blocked
  std::int8_t side = 1;         // follow: +1 obstacle counter-clockwise of heading, -1 clockwise
  std::int8_t aborted = -1;     // direction of the aborted move (Dir), -1 for none
  // --- flags
  bool started : 1 = false;
  bool dissolved : 1 = false;       // the formation has dissolved (team goal reached)
  bool boosting : 1 = false;
  bool goal_reached : 1 = false;    // this UAV's final goal (or slot after dissolve) reached
  bool in_narrow : 1 = false;       // left and right sensors both active at the last decision
  bool root : 1 = false;            // this UAV leads the team (UAV 0, or promoted)
  bool leader_is_root : 1 = false;  // the leader said it leads the team
  bool heard : 1 = false;           // the leader has been heard since this UAV attached to it
  bool repaired_attach : 1 = false; // attached by a repair: may move up again if this one is silent too
  bool has_leader_position : 1 = false;  // follower: leader_position holds a received position
  bool layered : 1 = false;         // flying on this UAV's passage layer
  bool returning : 1 = false;       // flying back after an aborted move
  bool aborted_by_beacon : 1 = false;  // ... aborted for a neighbour's beacon (another UAV, not a place)
  bool loop_flipped : 1 = false;    // the team leader has tried the other way round
  bool climb_failed : 1 = false;    // this maneuver found no way over the obstacle
};
static_assert(sizeof(ControllerState) <= 224, "controller memory per UAV");

// m, the slot of follower params.id relative to `leader`, the UAV it follows:
// the plan's (params.slot_offset) when that is its planned leader, else
// (after a repair) the difference of the two UAVs' slots in the team plan.
// The simulator measures formation error from the same slot.
Vec3 SlotOffsetTo(const ControllerParams& params, std::int32_t leader);
// The slot relative to the leader the controller follows now.
inline Vec3 SlotOffsetNow(const ControllerParams& params, const ControllerState& state) {
  return SlotOffsetTo(params, state.leader);
}

// A neighbour's position beacon (comms.beacon_hz, docs/algorithm.md §12): where
// it was and where it was flying to when it sent it. On the wire: kind, sender,
// position, target (float32): kBeaconBytes.
struct Beacon {
  std::uint32_t sender = 0;
  Position3f position;
  Position3f target;
};
inline constexpr std::size_t kBeaconBytes = 1 + 4 + 2 * 3 * 4;
static_assert(kBeaconBytes <= kMaxMessageBytes, "a beacon must fit a Crazyflie radio packet");
inline constexpr std::int32_t kMaxBeacons = 8;  // the nearest neighbours' beacons a controller gets

struct ControllerInput {
  Real time_s = 0.0f;
  Vec3 position;                   // m, the UAV's own position estimate
  SensorReadings sensors;
  const Message* inbox = nullptr;  // messages received since the last tick
  std::int32_t inbox_count = 0;
  // the last beacon heard from each neighbour in beacon range, nearest first
  // (at most kMaxBeacons; none when comms.beacon_hz is 0)
  const Beacon* beacons = nullptr;
  std::int32_t beacon_count = 0;
};

struct ControllerOutput {
  Vec3 target;                // m, where to fly now
  Real speed_mps = 0.0f;     // at most this fast
  Mode mode = Mode::kWait;
  bool send = false;          // broadcast `message` to this UAV's followers
  Message message;
  bool in_narrow = false;     // inside a narrow passage (for flow-rate accounting)
  bool decided = false;       // a new lattice coordinate was chosen this tick
  bool dissolved = false;     // the formation has dissolved for this UAV
  bool goal_reached = false;  // this UAV's final goal (or held slot) is reached
  std::int32_t leader = -1;   // the UAV followed now (-1: leads the team); its slot: SlotOffsetNow
  bool repaired = false;      // re-attached or promoted this tick
  // planning with memory (docs/algorithm.md §12)
  bool wants_map = false;         // hand over workspace->map.plan (its words memory_kib KiB, zeroed) before the next tick
  bool goal_unreachable = false;  // the map proved this UAV's goal unreachable: it hovers
};

// Sets up the state of a UAV hovering at `start`.
void ControllerInit(const ControllerParams& params, Vec3 start, ControllerState* state);

// The centres of the cells a planning map holds marked (docs/algorithm.md
// §12: what the UAV remembers seeing occupied), oldest first, in the world
// frame: writes at most `capacity` and returns how many it holds (0 when the
// map is not laid out). For reports and tests; the controller never calls it.
std::uint32_t PlanMapMarks(const PlanMap& map, float (*centres)[3], std::uint32_t capacity);

// One controller tick. Decides a new lattice coordinate when the UAV has
// reached its current one; otherwise keeps flying (with a safety reflex when an
// unseen obstacle appears close in the direction of travel).
void ControllerStep(const ControllerParams& params, ControllerState* state,
                    const ControllerInput& input, ControllerOutput* output);

}  // namespace triflock::core
