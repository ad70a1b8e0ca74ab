# The cost of one camera frame in one stage of a follower's pipeline (tracker, interface,
# planner, controller): latency instrumentation, published by each stage on `pipeline_timing`.
# Why a new message: nothing standard carries a per-frame CPU time together with the frame it
# belongs to; diagnostics aggregate over time and lose the frame.
#
# header.stamp:    the stamp of the camera image this work belongs to (the source stamp)
# header.frame_id: unused (empty)

std_msgs/Header header

string stage            # "tracker" | "interface" | "planner" | "controller"
float64 cpu_ms          # CPU time of the callback that did this stage's work (thread CPU clock), ms
float64 start_mono_s    # CLOCK_MONOTONIC when the callback started, s (comparable across processes on one host)
float64 end_mono_s      # CLOCK_MONOTONIC when its output was published, s
