name: r13a-chatty-prose-dining
batch: "reading-r13a"
style: "chatty-prose"
description: >
  Oh, the dining table is a bit of a disaster after Sunday lunch, honestly, my
  sister-in-law stayed until nearly four and we just never got round to clearing
  up. The gravy boat is still sitting in the middle, half full, and I'm dreading
  washing it. Three wine glasses are dotted about: Tom's still has a bit of red
  in it because he always leaves the last sip (drives me mad), and the other two
  are empty. The tall white candle at the far end burned right down, so it's
  barely more than a stub now. Someone left the bread basket by my place with
  two rolls nobody wanted, which is a shame because I got them from the nice
  bakery. The big wooden salad bowl is empty and the two salad servers are lying
  across the top of it. Oh, and the pepper grinder, the tall black one my mum
  gave us, is right next to the candle. There's also a folded green napkin on
  the left corner that I don't think anyone even used.
requests:
  - text: "could you grab the glass that still has wine in it"
    targets: [glass-1]
  - text: "an empty wine glass"
    targets: [glass-2, glass-3]
  - text: "pass me one of the rolls"
    targets: [roll-1, roll-2]
  - text: "the salad bowl please"
    targets: [bowl-1]
  - text: "the pepper"
    targets: [grinder-1]
  - text: "bring me the candle"
    targets: [candle-1]
objects:
  - id: gravy-boat-1
    category: gravy boat
    position: [0.00, 0.50, 0.04]
    state: half full
  - id: glass-1
    category: wine glass
    position: [0.45, 0.35, 0.09]
    contents: red wine
  - id: glass-2
    category: wine glass
    position: [-0.40, 0.60, 0.09]
    state: empty
  - id: glass-3
    category: wine glass
    position: [0.30, 0.70, 0.09]
    state: empty
  - id: candle-1
    category: candle
    position: [0.10, 0.92, 0.03]
    color: white
    state: burned down
  - id: grinder-1
    category: pepper grinder
    position: [0.22, 0.90, 0.10]
    color: black
  - id: basket-1
    category: bread basket
    position: [-0.25, 0.15, 0.05]
  - id: roll-1
    category: roll
    position: [-0.27, 0.15, 0.06]
    in: basket-1
  - id: roll-2
    category: roll
    position: [-0.22, 0.16, 0.06]
    in: basket-1
  - id: bowl-1
    category: salad bowl
    position: [0.05, 0.30, 0.06]
    material: wooden
    size: big
    state: empty
  - id: server-1
    category: salad server
    position: [0.02, 0.30, 0.13]
    rests_on: bowl-1
  - id: server-2
    category: salad server
    position: [0.08, 0.30, 0.13]
    rests_on: bowl-1
  - id: napkin-1
    category: napkin
    position: [-0.70, 0.08, 0.01]
    color: green
    state: folded
