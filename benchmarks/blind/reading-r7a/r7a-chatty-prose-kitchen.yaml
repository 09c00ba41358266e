name: r7a-chatty-prose-kitchen
batch: "reading-r7a"
style: "chatty-prose"
description: >
  Right, so it's one of those Tuesday mornings where everyone's running late, and the kitchen table really shows it.
  Sam's maths worksheet is at the front left with a chewed yellow pencil lying on top of it; he swears he finished it and I have my doubts.
  Next to that is his cereal bowl, still half full of soggy cornflakes because he "wasn't hungry", which means he'll be starving by ten.
  My coffee is in the striped mug on the right, and I've reheated it twice already, which tells you everything about my week.
  The milk carton is out too, near the back, and I really must put it back in the fridge before it turns.
  Beside the milk there are two lunchboxes, a purple one for Mia and a dinosaur one for Sam, both packed, thank goodness.
  And my car keys are buried under the post in the middle, which is just three envelopes in a little pile that I keep meaning to open.
requests:
  - text: bring me my coffee would you
    targets: [mug-1]
  - text: Sam's lunchbox
    targets: [lunchbox-2]
  - text: hand me a lunchbox
    targets: [lunchbox-1, lunchbox-2]
  - text: where are my car keys, get them for me
    targets: [keys-1]
  - text: one of the envelopes
    targets: [envelope-1, envelope-2, envelope-3]
  - text: the pencil
    targets: [pencil-1]
objects:
  - id: worksheet-1
    category: worksheet
    kind: maths
    position: [-0.35, 0.12, 0.005]
  - id: pencil-1
    category: pencil
    color: yellow
    state: chewed
    position: [-0.35, 0.12, 0.015]
    rests_on: worksheet-1
  - id: bowl-1
    category: bowl
    kind: cereal
    contents: cornflakes
    state: half full
    position: [-0.15, 0.15, 0.04]
  - id: mug-1
    category: mug
    pattern: striped
    contents: coffee
    position: [0.42, 0.20, 0.05]
  - id: carton-1
    category: carton
    contents: milk
    position: [0.10, 0.68, 0.10]
  - id: lunchbox-1
    category: lunchbox
    color: purple
    position: [0.28, 0.66, 0.05]
  - id: lunchbox-2
    category: lunchbox
    pattern: dinosaur
    position: [0.45, 0.66, 0.05]
  - id: keys-1
    category: keys
    kind: car
    position: [0.05, 0.38, 0.01]
  - id: envelope-1
    category: envelope
    position: [0.05, 0.38, 0.022]
    rests_on: keys-1
  - id: envelope-2
    category: envelope
    position: [0.05, 0.38, 0.026]
    rests_on: envelope-1
  - id: envelope-3
    category: envelope
    position: [0.05, 0.38, 0.030]
    rests_on: envelope-2
