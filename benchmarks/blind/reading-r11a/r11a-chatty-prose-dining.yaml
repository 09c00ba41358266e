name: r11a-chatty-prose-dining
batch: "reading-r11a"
style: "chatty-prose"
description: >
  Oh, the dining table is a bit of a state, honestly, we had the in-laws over for
  Sunday lunch and nobody's cleared it yet because the football came on and that
  was that. The big white serving dish is still sitting in the middle with the last
  few roast potatoes in it, which I'm sure Dave will pick at later when he thinks
  nobody's looking. Three wine glasses got left behind: two of them are empty, and
  the third still has a splash of red in it, that one's Marge's, she always leaves
  a bit, I think it's a manners thing from her mother. The gravy boat is right next
  to the serving dish and it's completely empty, scraped clean, and I'm rather
  proud of that gravy if I'm honest. Somebody folded their napkin into a neat little
  triangle and left it over by the far edge, which is so like my sister-in-law. Oh,
  and the candle on the right-hand side burned right down to a stub because I forgot
  to blow it out, whoops. The salt mill should be somewhere near the candle too.
requests:
  - text: "can you bring me Marge's glass"
    targets: [glass-3]
  - text: "I need an empty wine glass"
    targets: [glass-1, glass-2]
  - text: "a wine glass"
    targets: [glass-1, glass-2, glass-3]
  - text: "the potatoes"
    targets: [dish-1]
  - text: "pass the salt"
    targets: [mill-1]
  - text: "that folded napkin"
    targets: [napkin-1]
objects:
  - id: dish-1
    category: serving dish
    position: [0.0, 0.45, 0.04]
    color: white
    size: big
    contents: roast potatoes
  - id: glass-1
    category: wine glass
    position: [-0.35, 0.3, 0.1]
    state: empty
  - id: glass-2
    category: wine glass
    position: [-0.2, 0.6, 0.1]
    state: empty
  - id: glass-3
    category: wine glass
    position: [0.25, 0.25, 0.1]
    contents: red wine
    owner: marge
  - id: gravy-boat-1
    category: gravy boat
    position: [-0.15, 0.42, 0.04]
    state: empty
  - id: napkin-1
    category: napkin
    position: [-0.1, 0.82, 0.01]
    state: folded
    shape: triangle
  - id: candle-1
    category: candle
    position: [0.5, 0.45, 0.03]
    state: burned down
  - id: mill-1
    category: salt mill
    position: [0.45, 0.35, 0.07]
