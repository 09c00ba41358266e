name: r9b-chatty-prose-dining
batch: "reading-r9b"
style: "chatty-prose"
description: >
  Oh, the dining table is a bit of a mess, sorry, we had my sister over last night and nobody
  had the energy to clear up afterwards. There's still the big white teapot in the middle,
  which honestly I love, it was my grandmother's. Next to it, on the left, are two wine glasses,
  one of them still has a bit of red in it, the other's empty. My nephew left his little
  toy car by the salt shaker, he'll be furious if it goes missing so be careful with it. Oh and
  there's a candle, the tall cream one, it burned down a bit but it's fine. I think there's also
  a napkin scrunched up near the front, and the pepper grinder is right at the back, I always
  forget where that thing goes.
requests:
  - text: could you bring me the empty wine glass
    targets: [glass-2]
  - text: a wine glass please
    targets: [glass-1, glass-2]
  - text: grab the toy car before he notices
    targets: [car-1]
  - text: pass the pepper
    targets: [grinder-1]
  - text: the teapot
    targets: [teapot-1]
objects:
  - {id: teapot-1, category: teapot, color: white, position: [0.0, 0.4, 0.1]}
  - {id: glass-1, category: wine glass, contents: red wine, position: [-0.25, 0.4, 0.1]}
  - {id: glass-2, category: wine glass, state: empty, position: [-0.32, 0.35, 0.1]}
  - {id: car-1, category: toy car, position: [0.25, 0.3, 0.02]}
  - {id: shaker-1, category: salt shaker, position: [0.22, 0.35, 0.04]}
  - {id: candle-1, category: candle, color: cream, position: [0.15, 0.5, 0.12]}
  - {id: napkin-1, category: napkin, state: scrunched, position: [0.05, 0.1, 0.02]}
  - {id: grinder-1, category: pepper grinder, position: [0.1, 0.7, 0.1]}
