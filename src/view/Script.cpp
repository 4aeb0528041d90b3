#include "view/Script.h"

namespace jitstar::view {

const char* const kSliderScript = R"JS(
(function () {
  var data = JSON.parse(document.getElementById('path-data').textContent);
  var slider = document.getElementById('frame');
  var label = document.getElementById('frame-label');
  slider.max = data.frames.length - 1;
  function px(panel, p) {
    return [panel.x0 + (p[panel.u] - panel.minU) * panel.scale,
            panel.y0 + (panel.maxV - p[panel.v]) * panel.scale];
  }
  function show(k) {
    var frame = data.frames[k];
    data.panels.forEach(function (panel) {
      frame.forEach(function (arm, a) {
        var pts = arm.map(function (p) { return px(panel, p).map(function (c) {
          return c.toFixed(1); }).join(','); });
        var line = document.getElementById('cur-' + panel.id + '-' + a);
        if (line) line.setAttribute('points', pts.join(' '));
        var tip = document.getElementById('tip-' + panel.id + '-' + a);
        if (tip) {
          var t = px(panel, arm[arm.length - 1]);
          tip.setAttribute('cx', t[0].toFixed(1));
          tip.setAttribute('cy', t[1].toFixed(1));
        }
      });
    });
    label.textContent = 'frame ' + k + ' of ' + (data.frames.length - 1) + ', arc length ' +
        data.lengths[k].toFixed(3) + ' of ' + data.lengths[data.lengths.length - 1].toFixed(3) +
        ' rad';
  }
  slider.addEventListener('input', function () { show(+slider.value); });
  show(0);
})();
)JS";

}  // namespace jitstar::view
