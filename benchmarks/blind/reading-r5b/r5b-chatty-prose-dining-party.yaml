name: r5b-chatty-prose-dining-party
batch: "reading-r5b"
style: "chatty-prose"
description: >
  Oh gosh, the dining table is still a state from Nana's seventy-fifth last
  night, I honestly haven't had the energy to face it yet. There's the big cake
  plate in the middle with the last slice of lemon drizzle sitting on it, which
  nobody wanted because we were all stuffed by then (Nana said it was the best
  one I've made, which was sweet of her, even if she says that every year).
  Next to that are a couple of wine glasses, and one of them still has a bit of
  red in the bottom, that'll be Uncle Pete's, he always leaves a drop "for
  luck". My daughter took her sparkly headband off at some point and left it
  over by the two tall white candles, which we never even got round to
  lighting in the end. Oh, and there's the gravy boat, empty, thank goodness,
  and a folded napkin, and the card from Nana's neighbour, the one with the
  little robin on the front, propped up near the edge where Nana was sitting.
requests:
  - text: could you grab me the glass that's still got wine in it
    targets: [glass-1]
  - text: one of the candles, please
    targets: [candle-1, candle-2]
  - text: bring me that last bit of cake
    targets: [cake-1]
  - text: a wine glass
    targets: [glass-1, glass-2]
  - text: the card with the robin
    targets: [card-1]
  - text: can you pass my daughter's headband
    targets: [headband-1]
objects:
  - {id: plate-1, category: plate, position: [0.00, 0.45, 0.01], kind: cake, size: big}
  - {id: cake-1, category: cake, position: [0.00, 0.45, 0.05], rests_on: plate-1, flavor: lemon drizzle, state: last slice}
  - {id: glass-1, category: wine glass, position: [0.25, 0.40, 0.09], contents: red wine}
  - {id: glass-2, category: wine glass, position: [0.32, 0.44, 0.09]}
  - {id: candle-1, category: candle, position: [-0.35, 0.55, 0.12], color: white, size: tall, state: unlit}
  - {id: candle-2, category: candle, position: [-0.28, 0.55, 0.12], color: white, size: tall, state: unlit}
  - {id: headband-1, category: headband, position: [-0.30, 0.45, 0.01], finish: sparkly}
  - {id: gravy-boat-1, category: gravy boat, position: [0.18, 0.60, 0.05], state: empty}
  - {id: napkin-1, category: napkin, position: [-0.15, 0.25, 0.01], state: folded}
  - {id: card-1, category: card, position: [0.45, 0.10, 0.08], pattern: robin}
