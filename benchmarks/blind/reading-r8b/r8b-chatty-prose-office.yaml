name: r8b-chatty-prose-office
batch: "reading-r8b"
style: "chatty-prose"
description: >
  So this is my desk at work, and in my defence it's Monday morning and I
  haven't really touched it since Thursday, because Friday was the team
  lunch and that went on, well, until about five. The monitor's at the back,
  obviously, and my keyboard is in front of it with a coffee ring on it,
  ugh. On the left corner there's the little green succulent Priya gave me
  when I started, which is somehow still alive, so that's one thing going
  right. I've got two mugs out, a white one that says World's Okayest
  Employee and a plain black one, plus a tiny yellow espresso cup that
  definitely isn't mine, no idea whose it is. My headphones are lying on the
  right next to a folder of printouts I really should have shredded by now.
  And there's a banana going slightly brown that I keep telling myself I'll
  eat today.
requests:
  - text: pass me a mug
    targets: [mug-1, mug-2]
  - text: the black one
    targets: [mug-2]
  - text: something I can drink out of
    targets: [mug-1, mug-2, cup-1]
  - text: the plant Priya gave me
    targets: [plant-1]
  - text: my headphones
    targets: [headphones-1]
  - text: hand me the banana
    targets: [banana-1]
objects:
  - id: monitor-1
    category: monitor
    position: [0.0, 0.65, 0.2]
  - id: keyboard-1
    category: keyboard
    mark: coffee ring
    position: [0.0, 0.35, 0.015]
  - id: plant-1
    category: plant
    kind: succulent
    color: green
    size: little
    position: [-0.5, 0.6, 0.06]
  - id: mug-1
    category: mug
    color: white
    text: "World's Okayest Employee"
    position: [-0.3, 0.3, 0.05]
  - id: mug-2
    category: mug
    color: black
    position: [-0.22, 0.42, 0.05]
  - id: cup-1
    category: espresso cup
    color: yellow
    size: tiny
    position: [0.25, 0.5, 0.03]
  - id: headphones-1
    category: headphones
    position: [0.42, 0.3, 0.03]
  - id: folder-1
    category: folder
    contents: printouts
    position: [0.45, 0.5, 0.01]
  - id: banana-1
    category: banana
    state: slightly brown
    position: [0.2, 0.15, 0.02]
