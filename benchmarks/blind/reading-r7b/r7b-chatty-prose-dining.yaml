name: r7b-chatty-prose-dining
batch: "reading-r7b"
style: "chatty-prose"
description: >
  Oh gosh, the dining table is still a mess from Saturday. My sister came over
  with her kids and we never cleared up properly, which I'm a bit embarrassed
  about, honestly. The blue serving bowl is in the middle, still half full of
  salad that nobody touched because of course the kids only wanted pasta.
  There are two wine glasses, one with a bit of red left in it (that was
  Tom's, he always leaves a sip) and the other one empty. My grandmother's
  brass candlestick is over on the left, with a candle in it that's burnt
  almost down to nothing. Somebody left their reading glasses right next to
  it; I think they're Dad's, he's been hunting for them all week. Oh, and
  there's a little white jug of cream near the front, and a stack of three
  paper napkins on the right that never got used.
requests:
  - text: could you grab me the empty wine glass?
    targets: [wine-glass-2]
  - text: I need a napkin
    targets: [napkin-1, napkin-2, napkin-3]
  - text: bring Dad his glasses
    targets: [reading-glasses-1]
  - text: the cream, please
    targets: [jug-1]
  - text: hand me Grandma's candlestick
    targets: [candlestick-1]
  - text: the salad
    targets: [bowl-1]
objects:
  - id: bowl-1
    category: bowl
    position: [0.0, 0.50, 0.06]
    color: blue
    kind: serving
    contents: salad
    state: half full
  - id: wine-glass-1
    category: wine glass
    position: [0.20, 0.40, 0.09]
    contents: red wine
  - id: wine-glass-2
    category: wine glass
    position: [0.28, 0.45, 0.09]
    state: empty
  - id: candlestick-1
    category: candlestick
    position: [-0.45, 0.50, 0.08]
    material: brass
  - id: candle-1
    category: candle
    position: [-0.45, 0.50, 0.17]
    rests_on: candlestick-1
    state: burnt down
  - id: reading-glasses-1
    category: reading glasses
    position: [-0.35, 0.42, 0.01]
  - id: jug-1
    category: jug
    position: [0.05, 0.15, 0.05]
    color: white
    contents: cream
  - id: napkin-1
    category: napkin
    position: [0.48, 0.25, 0.002]
    material: paper
  - id: napkin-2
    category: napkin
    position: [0.48, 0.25, 0.006]
    rests_on: napkin-1
    material: paper
  - id: napkin-3
    category: napkin
    position: [0.48, 0.25, 0.010]
    rests_on: napkin-2
    material: paper
