name: r11b-chatty-prose-dining
batch: "reading-r11b"
style: "chatty-prose"
description: >
  So the dining table is still a mess from Sunday lunch, honestly I haven't had the heart
  to clear it because my sister left straight after dessert and we never really got to talk.
  The big white serving dish is still in the middle with three roast potatoes left in it,
  stone cold by now obviously. Grandma's gravy boat is right next to it, the one with the
  chipped spout that nobody is allowed to throw away, don't even suggest it. Somebody left
  two wine glasses at the end nearest me, one still has a bit of red in the bottom and the
  other one's empty. My nephew's plastic cup with the dinosaurs on it is over on the right,
  he insisted on bringing it from home, bless him. Oh, and the salt and pepper are there too,
  the little silver ones, plus a folded napkin that nobody even used. I'll deal with it all
  tomorrow, probably.
requests:
  - text: could you get me a wine glass
    targets: [glass-1, glass-2]
  - text: the empty glass
    targets: [glass-2]
  - text: pass me one of those potatoes
    targets: [potato-1, potato-2, potato-3]
  - text: the dinosaur cup
    targets: [cup-1]
  - text: bring me grandma's gravy boat, carefully
    targets: [gravyboat-1]
  - text: the pepper please
    targets: [pepper-1]
objects:
  - {id: dish-1, category: serving dish, position: [0.0, 0.5, 0.03], color: white, size: big}
  - {id: potato-1, category: potato, position: [-0.04, 0.49, 0.04], in: dish-1, state: cold}
  - {id: potato-2, category: potato, position: [0.02, 0.52, 0.04], in: dish-1, state: cold}
  - {id: potato-3, category: potato, position: [0.05, 0.47, 0.04], in: dish-1, state: cold}
  - {id: gravyboat-1, category: gravy boat, position: [0.2, 0.5, 0.05], state: chipped, owner: grandma}
  - {id: glass-1, category: wine glass, position: [-0.1, 0.12, 0.1], contents: red wine}
  - {id: glass-2, category: wine glass, position: [0.05, 0.1, 0.1], state: empty}
  - {id: cup-1, category: cup, position: [0.6, 0.35, 0.06], material: plastic, pattern: dinosaurs, owner: nephew}
  - {id: salt-1, category: salt shaker, position: [-0.2, 0.55, 0.04], color: silver, size: little}
  - {id: pepper-1, category: pepper shaker, position: [-0.16, 0.55, 0.04], color: silver, size: little}
  - {id: napkin-1, category: napkin, position: [-0.4, 0.3, 0.01], state: folded}
