name: r10b-terse-list-bathroom
batch: "reading-r10b"
style: "terse-list"
description: >
  Toothbrush, blue. Another toothbrush, green. Tube of toothpaste, cap off.
  Razor, bar of soap, comb, small folded towel, bottle of mouthwash.
requests:
  - text: toothbrush please
    targets: [toothbrush-1, toothbrush-2]
  - text: the green toothbrush
    targets: [toothbrush-2]
  - text: can I have the toothpaste
    targets: [tube-1]
  - text: mouthwash
    targets: [bottle-1]
  - text: pass me the dental floss
    targets: []
  - text: the towel
    targets: [towel-1]
objects:
  - id: toothbrush-1
    category: toothbrush
    position: [-0.3, 0.3, 0.01]
    color: blue
  - id: toothbrush-2
    category: toothbrush
    position: [-0.25, 0.33, 0.01]
    color: green
  - id: tube-1
    category: tube
    position: [-0.1, 0.25, 0.015]
    contents: toothpaste
    state: cap off
  - id: razor-1
    category: razor
    position: [0.1, 0.2, 0.01]
  - id: soap-1
    category: soap
    position: [0.25, 0.35, 0.015]
    kind: bar
  - id: comb-1
    category: comb
    position: [0.05, 0.45, 0.005]
  - id: towel-1
    category: towel
    position: [0.4, 0.2, 0.02]
    size: small
    state: folded
  - id: bottle-1
    category: bottle
    position: [0.3, 0.6, 0.1]
    contents: mouthwash
