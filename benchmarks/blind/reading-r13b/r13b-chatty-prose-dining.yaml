name: r13b-chatty-prose-dining
batch: "reading-r13b"
style: "chatty-prose"
description: >
  Oh, the dining table is still a bit of a state from Saturday, honestly I haven't
  had the heart to clear it yet. Mum's good gravy boat is sitting right in the
  middle, the white one with the little gold rim, and I keep meaning to wash it
  before she asks after it. There are two wine glasses at the end nearest you, and
  the one on the left still has a bit of red in it, which was Tom's, of course, he
  never finishes anything. Over on the right is the big salad bowl, empty now,
  thank goodness, with the wooden salad servers lying across the top of it.
  Somebody left their reading glasses by the candlestick on the left side, I think
  they're Auntie Pat's, so please don't sit on them. Oh, and there's a box of
  matches right next to the candlestick. Right at the back there's a little stack
  of three napkins, the green linen ones, all folded, which nobody even used in
  the end.
requests:
  - text: could you pass me the gravy boat
    targets: [gravy-1]
  - text: Tom's glass
    targets: [glass-1]
  - text: a wine glass
    targets: [glass-1, glass-2]
  - text: the napkin on top
    targets: [napkin-3]
  - text: Auntie Pat's glasses
    targets: [reading-1]
  - text: I'll take the salad bowl
    targets: [bowl-1]
  - text: the matches
    targets: [box-1]
objects:
  - id: gravy-1
    category: gravy boat
    position: [0.00, 0.45, 0.05]
    color: white
    rim: gold
    owner: mum
  - id: glass-1
    category: wine glass
    position: [-0.10, 0.15, 0.09]
    contents: red wine
    owner: tom
  - id: glass-2
    category: wine glass
    position: [0.05, 0.15, 0.09]
  - id: bowl-1
    category: salad bowl
    position: [0.45, 0.40, 0.06]
    state: empty
  - id: server-1
    category: salad server
    position: [0.43, 0.40, 0.13]
    rests_on: bowl-1
    material: wood
  - id: server-2
    category: salad server
    position: [0.47, 0.40, 0.13]
    rests_on: bowl-1
    material: wood
  - id: candle-1
    category: candlestick
    position: [-0.45, 0.45, 0.12]
  - id: reading-1
    category: reading glasses
    position: [-0.38, 0.35, 0.01]
    owner: auntie pat
  - id: box-1
    category: box
    position: [-0.52, 0.38, 0.01]
    contents: matches
  - id: napkin-1
    category: napkin
    position: [0.10, 0.70, 0.005]
    color: green
    material: linen
    state: folded
  - id: napkin-2
    category: napkin
    position: [0.10, 0.70, 0.015]
    rests_on: napkin-1
    color: green
    material: linen
    state: folded
  - id: napkin-3
    category: napkin
    position: [0.10, 0.70, 0.025]
    rests_on: napkin-2
    color: green
    material: linen
    state: folded
