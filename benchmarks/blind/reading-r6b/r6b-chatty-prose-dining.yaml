name: r6b-chatty-prose-dining
batch: "reading-r6b"
style: "chatty-prose"
description: >
  Okay, so this is the dining table after Sunday lunch, and honestly it's a bit
  of a disaster because my sister's lot left before anyone had a chance to clear
  up. There are still three wine glasses out on the left, two of them with a bit
  of red left in the bottom and one that's completely empty; that one was Gran's,
  she only really drinks water but she likes having a glass to hold. The white
  gravy boat is sitting right in the middle, next to a tall blue candle that
  burned down about halfway before somebody finally remembered to blow it out.
  Down at my end there's a crumpled linen napkin, and the salt and pepper, the
  little glass shakers Mum gave us when we moved in, are over by the back edge.
  Oh, and the cake stand is on the right with two slices of lemon drizzle still
  on it, which I am absolutely claiming for tomorrow. I think that's everything,
  apart from an alarming amount of crumbs.
requests:
  - text: pass me a wine glass
    targets: [glass-1, glass-2, glass-3]
  - text: Gran's glass
    targets: [glass-3]
  - text: grab a slice of that lemon cake
    targets: [slice-1, slice-2]
  - text: the pepper
    targets: [shaker-2]
  - text: can you move the candle out of the way
    targets: [candle-1]
  - text: a glass with some wine left in it
    targets: [glass-1, glass-2]
objects:
  - id: glass-1
    category: wine glass
    position: [-0.35, 0.38, 0.09]
    contents: red wine
  - id: glass-2
    category: wine glass
    position: [-0.25, 0.44, 0.09]
    contents: red wine
  - id: glass-3
    category: wine glass
    position: [-0.28, 0.28, 0.09]
    state: empty
  - id: gravy-1
    category: gravy boat
    position: [-0.02, 0.40, 0.05]
    color: white
  - id: candle-1
    category: candle
    position: [0.10, 0.42, 0.10]
    color: blue
    height: tall
    state: half burnt
  - id: napkin-1
    category: napkin
    position: [0.00, 0.08, 0.01]
    material: linen
    state: crumpled
  - id: shaker-1
    category: salt shaker
    position: [-0.05, 0.68, 0.04]
    material: glass
    size: little
  - id: shaker-2
    category: pepper shaker
    position: [0.05, 0.68, 0.04]
    material: glass
    size: little
  - id: stand-1
    category: cake stand
    position: [0.42, 0.40, 0.07]
  - id: slice-1
    category: slice of cake
    position: [0.39, 0.40, 0.16]
    rests_on: stand-1
    flavor: lemon drizzle
  - id: slice-2
    category: slice of cake
    position: [0.45, 0.41, 0.16]
    rests_on: stand-1
    flavor: lemon drizzle
