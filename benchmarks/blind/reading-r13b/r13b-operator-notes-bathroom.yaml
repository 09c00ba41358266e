name: r13b-operator-notes-bathroom
batch: "reading-r13b"
style: "operator-notes"
description: >
  Bathroom vanity top; the basin itself is not counted. Left of basin, front to
  back: toothbrush cup holding 2 toothbrushes (1 green, 1 white); tube of
  toothpaste lying flat; soap dispenser. Right of basin: grey hand towel, folded,
  with an unwrapped bar of soap resting on it. Rear right corner: one pink
  disposable razor; can of shaving foam, cap on, standing just behind the razor.
  Total 9 items including the toothbrushes.
requests:
  - text: the green toothbrush
    targets: [brush-1]
  - text: a toothbrush
    targets: [brush-1, brush-2]
  - text: hand me the towel
    targets: [towel-1]
  - text: something to wash my hands with
    targets: [soap-1, dispenser-1]
  - text: the razor
    targets: [razor-1]
  - text: shaving foam
    targets: [can-1]
objects:
  - id: cup-1
    category: cup
    position: [-0.40, 0.12, 0.05]
    kind: toothbrush
  - id: brush-1
    category: toothbrush
    position: [-0.41, 0.12, 0.10]
    in: cup-1
    color: green
  - id: brush-2
    category: toothbrush
    position: [-0.39, 0.12, 0.10]
    in: cup-1
    color: white
  - id: tube-1
    category: tube
    position: [-0.40, 0.28, 0.015]
    contents: toothpaste
  - id: dispenser-1
    category: soap dispenser
    position: [-0.40, 0.45, 0.08]
  - id: towel-1
    category: hand towel
    position: [0.35, 0.20, 0.02]
    color: grey
    state: folded
  - id: soap-1
    category: soap
    position: [0.35, 0.20, 0.05]
    rests_on: towel-1
    shape: bar
    state: unwrapped
  - id: razor-1
    category: razor
    position: [0.50, 0.42, 0.01]
    color: pink
    kind: disposable
  - id: can-1
    category: can
    position: [0.50, 0.52, 0.09]
    contents: shaving foam
    cap: "on"
