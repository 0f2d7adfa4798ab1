#pragma once
// The viewer's ECG section (issue 9), a Dear ImGui window of its own: the source and its state,
// gating mode and detector, heart rate, whether the heart is gated or running free (and why),
// the measured frame latency and the step the step control picked; and a strip chart of the
// last seconds: the ECG with the detected R peaks marked, and under it the R-R share each frame
// showed (green gated, orange free-running).
namespace cardio {

class GatedDisplay;
class LiveGating;

class EcgPanel {
 public:
  // Draws inside the current ImGui frame; `nowS` on the acquisition clock; `paused`: the user
  // froze the beat (space), which suspends the gating on screen.
  void draw(const LiveGating& gating, const GatedDisplay& display, double nowS, bool paused);

 private:
  void drawStrip(const LiveGating& gating, double nowS);
};

}  // namespace cardio
