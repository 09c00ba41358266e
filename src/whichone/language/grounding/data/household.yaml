# Household knowledge for request grounding: what common tabletop things and brands are,
# and which properties they have. Written from general knowledge (source: general) or
# taken from WordNet's hypernyms (source: wordnet); never from a benchmark's answers.
# Schema: whichone.language.grounding.household (validated by tests/language/grounding/test_household.py).
#
# things:     name -> is (what it is a kind of), has / lacks (properties), source.
#             Properties and kinds are inherited along `is`; the nearest say wins
#             (decaf coffee lacks caffeine although coffee has it).
# brands:     brand -> the same fields; a brand is what its product is (pepsi is a cola).
# properties: name -> how requests say it (adjectives, nouns after "with", negatives),
#             which object words mark it, and how reasons name it. `closed`: the file lists
#             what has it; `ambient`: a temperature, which a thing that is neither food nor
#             drink lacks unless said; `may_have`: kinds that may have it unsaid (a kettle).
# needs:      words of a need ("I'm thirsty") -> the properties that meet it (any of them).
version: 1

properties:
  drinkable: {consumable: true,noun: drinks, one: a drink, adjectives: [drinkable], source: general}
  edible: {consumable: true,noun: food, one: something to eat, adjectives: [edible], source: general}
  caffeinated:
    consumable: true
    noun: caffeinated
    adjectives: [caffeinated]
    negatives: [decaf, decaffeinated, caffeine-free, uncaffeinated]
    nouns: [caffeine]
    markers: [caffeinated]
    anti_markers: [decaf, decaffeinated, caffeine-free, uncaffeinated, herbal]
    source: general
  carbonated:
    consumable: true
    noun: fizzy
    one: fizzy
    adjectives: [carbonated, fizzy, sparkling, bubbly, effervescent]
    negatives: [flat, still, uncarbonated]
    nouns: [bubbles, fizz, carbonation, gas]
    markers: [sparkling, carbonated, fizzy]
    anti_markers: [still, flat]
    source: general
  sweet:
    consumable: true
    noun: sweet
    adjectives: [sweet, sugary, sweetened]
    negatives: [unsweetened, sugar-free, diet, savory, savoury]
    nouns: [sugar, sweetness, sweetener]
    markers: [sweet, sweetened]
    anti_markers: [unsweetened, sugar-free, sugar free, sugarless, zero sugar, no sugar, no added sugar, diet, zero]
    source: general
  salty:
    consumable: true
    noun: salty
    adjectives: [salty, savory, savoury, salted]
    negatives: [unsalted]
    nouns: [salt, saltiness]
    markers: [salted, salty]
    anti_markers: [unsalted]
    source: general
  bitter: {consumable: true, noun: bitter, adjectives: [bitter], nouns: [bitterness], source: general}
  sour: {consumable: true,noun: sour, adjectives: [sour, tart], source: general}
  spicy:
    consumable: true
    noun: spicy
    adjectives: [spicy, peppery, fiery]
    negatives: [mild]
    nouns: [spice, heat, chili, chilli]
    markers: [spicy, jalapeno, chili, chilli, sriracha, habanero, peri-peri, jalapeño]
    anti_markers: [mild]
    source: general
  hot:
    noun: hot
    adjectives: [hot, warm, heated, steaming, boiling]
    markers: [hot, warm, steaming, heated, boiling, simmering, sizzling, lit, burning, toasty, piping]
    anti_markers: [cold, iced, chilled, frozen, cool]
    ambient: true
    may_have: [appliance, heat source, pot, pan, kettle, tableware, teapot, jug, pitcher, thermos, flask]
    source: general
  cold:
    noun: cold
    adjectives: [cold, chilled, iced, cool, frozen]
    negatives: [warm]
    markers: [cold, chilled, iced, frozen, cool, icy, refrigerated, ice-cold]
    anti_markers: [hot, warm, steaming]
    ambient: true
    may_have: [tableware, jug, pitcher, thermos, flask, bottle, can, cooler, ice pack]
    source: general
  alcoholic:
    consumable: true
    noun: alcoholic
    adjectives: [alcoholic, boozy]
    negatives: [non-alcoholic, alcohol-free]
    nouns: [alcohol, booze]
    markers: [alcoholic]
    anti_markers: [non-alcoholic, alcohol-free]
    source: general
  sharp:
    noun: sharp
    one: sharp
    adjectives: [sharp, pointy, pointed, bladed]
    negatives: [blunt, dull]
    nouns: [blade, point, edge]
    wordnet_anchors: [cutting_implement.n.01, edge_tool.n.01, saw.n.02]
    source: wordnet
  reading: {noun: things to read, one: a thing to read, source: general}
  writing: {noun: things to write with, one: a thing to write with, source: general}
  cutting: {noun: things to cut with, one: a thing to cut with, verbs: [halve, dice, carve, mince, snip, shred, quarter, fillet], source: general}
  cleaning:
    noun: things to clean with
    one: a thing to clean with
    verbs: [clean, cleaning, wipe, wiping, wash, washing, scrub, mop, dry, disinfect]
    adjectives: [absorbent]
    source: general
  dirty:
    noun: dirty
    adjectives: [dirty, used, stained, filthy, greasy, muddy, grubby, soiled, mucky]
    negatives: [clean, spotless]
    markers: [dirty, used, stained, filthy, greasy, muddy, soiled, grubby, mucky]
    anti_markers: [clean, washed, spotless, new, unused]
    source: general
  clean:
    noun: clean
    adjectives: [clean, washed, spotless]
    negatives: [dirty, used]
    markers: [clean, washed, spotless, unused, new]
    anti_markers: [dirty, used, stained, filthy, greasy, muddy, soiled]
    source: general
  fragile:
    noun: fragile
    adjectives: [fragile, breakable, delicate]
    negatives: [unbreakable, sturdy, shatterproof]
    markers: [glass, porcelain, ceramic, china, crystal]
    anti_markers: [plastic, steel, metal, wood, wooden, rubber, silicone, paper, cardboard]
    source: general
  dairy:
    consumable: true
    noun: dairy
    one: dairy
    adjectives: [dairy, milky]
    negatives: [dairy-free, non-dairy, vegan, lactose-free]
    nouns: [dairy, lactose]
    markers: [dairy]
    anti_markers: [dairy-free, non-dairy, vegan]
    source: general
  soft:
    noun: soft
    adjectives: [soft, fluffy, cuddly, plush, squishy, squashy, fuzzy]
    negatives: [hard]
    markers: [soft, plush, fluffy, cuddly, fleece, velvet]
    anti_markers: [hard]
    source: general
  fragrant:
    noun: fragrant
    adjectives: [fragrant, scented, perfumed, aromatic]
    markers: [scented, fragrant, perfumed]
    anti_markers: [unscented, fragrance-free]
    closed: true
    may_have: [food, drink, candle]
    source: general
  sticky:
    noun: sticky
    adjectives: [sticky, adhesive, tacky, self-adhesive]
    markers: [adhesive, sticky, self-adhesive]
    closed: true
    source: general
  moisturising:
    noun: moisturising
    adjectives: [moisturising, moisturizing, hydrating, nourishing, soothing]
    closed: true
    source: general
  kick:
    consumable: true
    noun: with a kick
    nouns: [kick, punch, buzz]
    any_of: [spicy, caffeinated, alcoholic]
    source: general
  crunchy:
    consumable: true
    noun: crunchy
    adjectives: [crunchy, crispy]
    negatives: [soggy]
    markers: [crunchy, crispy]
    anti_markers: [soggy]
    source: general
  chocolatey:
    consumable: true
    noun: chocolatey
    adjectives: [chocolatey, chocolaty]
    markers: [chocolate, chocolatey, cocoa]
    source: general
  minty:
    noun: minty
    adjectives: [minty, pepperminty]
    markers: [mint, minty, peppermint, spearmint, menthol]
    closed: true
    source: general
  chewy:
    consumable: true
    noun: chewy
    adjectives: [chewy]
    markers: [chewy]
    source: general

needs:
  # Specific needs first: the first entry whose words appear wins.
  - {words: ["off", remove, removed], kinds: [makeup remover, cotton pads, cleanser], after: [makeup, make-up, mascara, eyeliner, foundation, lipstick], source: general}
  - {words: [makeup, make-up, mascara, eyeliner], kinds: [makeup remover, cotton pads, cleanser], after: [remove, removing, wipe, get, take], source: general}
  - {words: [eyebrow, eyebrows, pluck, ingrown hair, stray hair], kinds: [tweezers], source: general}
  - {words: [getting burned, getting burnt, burning in the sun, getting sunburnt, getting sunburned, sun cream], kinds: [sunscreen, aloe vera], source: general}
  - {words: [dripped, spilled, spilt, splashed, stain, stained], kinds: [napkin, paper towel, tissue, cloth, wipes, stain remover], after: [shirt, top, dress, trousers, jeans, tie, sauce, wine, coffee, ketchup, i, "'ve", just], source: general}
  - {words: [crumbs, crumb, dust, dusty, dirt, sand, pet hair, dog hair, cat hair], kinds: [vacuum, dustpan, brush], after: [there, "there's", is, are, all, got, covered], source: general}
  - {words: [too loud, too quiet, turn it down, turn it up, the volume, volume, change the channel, channel, mute], kinds: [remote], source: general}
  - {words: [too loud, too quiet, blaring], kinds: [remote], after: [tv, telly, television, music, radio, it, this, sound, film, show], source: general}
  - {words: [flat, puncture, punctured, went down, gone down, keeps going down], kinds: [pump, tyre gauge, puncture patches, tyre lever, inner tube], after: [tyre, tire, tyres, tires, wheel, "tyre's", "tire's", bike], source: general}
  - {words: [floss, flossing], kinds: [floss, floss picks], source: general}
  - {words: [dry, cracked, cracking, rough, chapped, flaky, peeling], kinds: [lotion, hand cream, moisturizer, lip balm], after: [hands, hand, skin, lips, face, feet, knuckles, elbows, fingers, heels], source: general}
  - {words: [bland, tasteless, needs salt, needs seasoning, needs more flavour, needs more flavor, no flavour, no flavor, no taste, underseasoned], kinds: [seasoning, condiment, sauce, gravy, butter], after: [is, are, "'s", taste, tastes, bit, so, too, really, very, a, this, these, it], source: general}
  - {words: [too bitter, so bitter, too strong, too sour, too tart], kinds: [sugar, sweetener, honey, milk], after: [is, are, "'s", way, far, much, bit, a, so, really, taste, tastes, this, it, coffee, tea], source: general}
  - {words: [out of the oven, from the oven, too hot to touch, too hot to hold, hot tray, hot pan, hot dish], kinds: [oven mitt, pot holder, tea towel], source: general}
  - {words: [sharpen, sharpening], after: [need, needs, to, want, have, gotta, got], kinds: [pencil sharpener, sharpener, knife sharpener, craft knife, utility knife, knife], source: general}
  - {words: [breath, bad breath, breath smells, garlic breath], kinds: [mints, chewing gum, gum, mouthwash, toothpaste, toothbrush], source: general}
  - {words: [highlight, stand out, jump out, mark the important, mark the key, mark up], kinds: [highlighter, marker, pen, pencil], source: general}
  - {words: [tie, tie up, tie back, tie them, tie it, bundle], kinds: [string, twine, hair tie, rubber band, ribbon, yarn, zip ties, tape], source: general}
  - {words: [grease, oil the pan, oil the tray, oil the tin, oil the dish, oil the grill, spray the pan, stop it sticking], kinds: [cooking oil, cooking spray, butter, baking paper], source: general}
  - {words: [sweeten], kinds: [sweetener, sugar, honey, syrup], source: general}
  - {words: [scrub], want: [cleaning], source: general}
  - {words: [protect my eyes, my eyes, eye protection, eyes], kinds: [safety glasses, goggles, eye drops], source: general}
  - {words: [protect my hands, my hands safe], kinds: [gloves, work gloves], source: general}
  - {words: [teeth, tooth, breath, dentist], kinds: [toothbrush, toothpaste, floss, mouthwash], source: general}
  - {words: [ears, ear, earwax, ear wax], kinds: [cotton swab, ear drops], source: general}
  - {words: [protect my finger, protect my fingers, prick my finger, pricking my finger, stab my finger, poke my finger, jab my finger], kinds: [thimble, gloves], source: general}
  - {words: [twisted, sprained, sprain, swollen, swelling, bruise, bruised, rolled my ankle], kinds: [ice pack, elastic bandage, bandage, painkiller], source: general}
  - {words: [pulled a muscle, sore muscles, stiff, back hurts, my back, cramp], kinds: [heating pad, painkiller], source: general}
  - {words: [wrap, strap up, support my], kinds: [elastic bandage, bandage, medical tape], source: general}
  - {words: [runny nose, sneeze, sneezing, blow my nose, stuffy, stuffed up, blocked up, bunged up, congested, flu], kinds: [tissue, decongestant, cold medicine], source: general}
  - {words: [headache, migraine, pain, ache, aches, hurts, sore, cramps], kinds: [painkiller], source: general}
  - {words: [stomach, heartburn, indigestion, upset, nauseous, nausea], kinds: [antacid, stomach medicine], source: general}
  - {words: [allergic, allergy, allergies, hay fever, hives, stung, sting], kinds: [allergy medicine, epinephrine injector], source: general}
  - {words: [fever, feverish, temperature, "a temp"], kinds: [thermometer, painkiller], source: general}
  - {words: [splinter], kinds: [tweezers, needle, pin], source: general}
  - {words: [cut my, cut myself, nick my, nicked my, nicked myself, bleeding, graze, scrape, scraped, wound, blister], kinds: [bandage, antiseptic, first aid cream, gauze], source: general}
  - {words: [burn, burned, burnt], kinds: [first aid cream, aloe vera, bandage], source: general}
  - {words: [wake me at, wake me up at, wake us at, wake us up at, wake me in the morning, wake me tomorrow, set an alarm, alarm, go off at, goes off at, up on time, oversleep, sleep through], kinds: [alarm clock, phone, clock], source: general}
  - {words: [falling asleep, sleepy, tired, drowsy, exhausted, pick-me-up, pick me up, wake me up, energy boost, boost, keep me going, keep me awake, keep me up, keep us up, keep us awake, perk me up, get me going, barely awake, half asleep, wake up, knackered, worn out, "'m beat", "am beat", shattered], want: [caffeinated], source: general}
  - {words: [sleep, asleep, insomnia], kinds: [sleep aid, herbal tea], source: general}
  - {words: [skin, lips, chapped, sunburn, sunburnt], kinds: [lotion, lip balm, moisturizer, sunscreen, aloe vera], source: general}
  - {words: [itch, itches, itchy, itching, bites, bitten, rash], kinds: [anti-itch cream, first aid cream, aloe vera, lotion, antihistamine], source: general}
  - {words: [undo, unpick, seam, unstitch, stitches out], kinds: [seam ripper, scissors], source: general}
  - {words: [sew, sewing, mend, hem, darn, stitch up], kinds: [needle, thread, sewing kit], source: general}
  - {words: [flat tyre, flat tire, tyre, tire, tyres, tires, pressure], kinds: [tyre gauge, pump], source: general}
  - {words: [cold, chilly, freezing, shivering, "warm up"], kinds: [blanket, sweater, hot drink, soup], source: general}
  - {words: [hair, tangled], kinds: [comb, hairbrush, shampoo, conditioner, hair tie, hair dryer, towel, hairspray, hair gel, hair clip, bobby pins], source: general}
  - {words: [mosquitoes, mosquito, midges, bugs are, insects are, bug bites, mozzies], kinds: [insect repellent], source: general}
  - {words: [see, dark, power cut, blackout], kinds: [flashlight, lamp, candle], source: general}
  - {words: [squeak, squeaks, squeaking, squeaky, stuck, rusty, creaking, creaky], kinds: [lubricant], source: general, after: [keeps, keep, is, are, "'s", been, squeak]}
  - {words: [sums, math, maths, calculate, add up, arithmetic], kinds: [calculator], source: general}
  - {words: [blunt], kinds: [pencil sharpener, sharpener, knife sharpener], source: general}
  - {words: [dark, gloomy], kinds: [flashlight, lamp, candle], after: [getting, is, "'s", too, so, really], source: general}
  - {words: [charge, charging, die, dying, dead, battery is low, low battery, flat battery], kinds: [charger, battery, power bank, cable], source: general}
  - {words: [call, phone, text], kinds: [phone], source: general}
  - {words: [papers together, staple, hold these, keep together], kinds: [stapler, paper clip, binder clip, clip, tape, rubber band], source: general}
  - {words: [stick, glue, tape up, fix this tear, seal, stuck together, stay stuck, stay together, stick together, stuck down, come unstuck, came unstuck, coming unstuck], kinds: [glue, glue stick, glue gun, tape], source: general}
  - {words: [wipe my nose], kinds: [tissue], source: general}
  # Uses: what a tool is for ("something to measure with").
  - {words: [measure, measuring], kinds: [ruler, tape measure, measuring cup, measuring spoon, protractor], source: general}
  - {words: [listen, music, hear], kinds: [headphones, earbuds, speaker], source: general}
  - {words: [light the, light a, light up, lighting], kinds: [lighter, matches], source: general}
  - {words: [rub out, erase, rubbing out, rub, mistake, mistakes, made a mistake, typo, typos, misspelled, misspelt, got it wrong, cross out, wrong answer, wrote the wrong, wrote it wrong, spelled it wrong, spelt it wrong], kinds: [eraser], source: general}
  - {words: [beat, whisk, stir, mix], kinds: [whisk, spoon, fork, hand mixer, stir stick, spatula, cocktail shaker, bar spoon], source: general}
  - {words: [a shot, shots, pour a measure], kinds: [jigger, shot glass], source: general}
  - {words: [pry, prise, lever, open the lid], kinds: [screwdriver, crowbar, knife, bottle opener], source: general}
  - {words: [draw a circle, circles], want: [writing], kinds: [compass], source: general}
  - {words: [mix some purple, mix some green, mix some orange, mix some brown, mix some pink, mix some grey, mix some gray, mix colours, mix colors, mix the paint, mix paint], kinds: [paint, palette], source: general}
  - {words: [colour, color, draw, paint, sketch], want: [writing], kinds: [paintbrush, paint, crayon, palette, watercolours], source: general}
  - {words: [spread], kinds: [knife, spatula], source: general}
  - {words: [eat with, eat it with, eat this with, eat the, eat my], kinds: [spoon, fork, chopsticks, knife], source: general}
  - {words: [put, put on, put it on, rest], kinds: [plate, tray, bowl, saucer, cutting board, coaster], source: general}
  - {words: [scoop, serve], kinds: [spoon, ladle], source: general}
  - {words: [flip], kinds: [spatula, tongs], source: general}
  - {words: [hammer, nail, bang in], kinds: [hammer, mallet], source: general}
  - {words: [screw, unscrew, tighten, loosen, bolt, nut], kinds: [screwdriver, drill, wrench, pliers, multi-tool], source: general}
  - {words: [straight line, rule a line, underline, draw a line], kinds: [ruler], source: general}
  - {words: [is straight, is level, straight, crooked, wonky, level], kinds: [level, spirit level, ruler], source: general}
  - {words: [are done, is done, look done, looks done, cooked through, is cooked, are cooked, cooked yet, done yet], kinds: [meat thermometer, thermometer], source: general}
  - {words: [check if, test if, voltage, live wire], kinds: [multimeter, voltage tester], source: general}
  - {words: [coming apart, falling apart, come apart, came apart, fell apart, torn, ripped, come unstuck], kinds: [glue, glue stick, tape, stapler], source: general}
  - {words: [pull apart, separate, prise apart, pry apart], kinds: [brick separator, pliers, tweezers], source: general}
  - {words: [take off, remove, nail polish], kinds: [nail polish remover, cotton pads, cotton swab], source: general}
  - {words: [cool, chill], want: [cold], source: general}
  - {words: [hang, pin up], kinds: [thumbtack, tape, hook], source: general}
  - {words: [dry, drying, wet, soaking, soaked, damp], kinds: [towel, hair dryer, paper towel, napkin, tissue], source: general}
  - {words: [thirsty, parched, dry, wilting, droopy, need water, needs water, need watering, needs watering], kinds: [watering can, spray bottle], after: [plant, plants, seedling, seedlings, flowers, herbs, garden, lawn, basil, tomatoes, roses, ferns], source: general}
  - {words: [thirsty, parched, dehydrated, dry], want: [drinkable], source: general}
  - {words: [hungry, starving, peckish, famished, snack], want: [edible], source: general}
  - {words: [energy, fuel, refuel, carbs], want: [caffeinated], kinds: [energy gel, energy bar, energy drink, sports drink], source: general}
  - {words: [tired, sleepy, exhausted, drowsy, "wake up"], want: [caffeinated], source: general}
  - {words: [sticky, dirty, filthy, grimy, grubby, messy, spilled, spill, spilt, wipe, clean, greasy, mess, mucky, knocked over, tipped over, all over], want: [cleaning], source: general}
  - {words: [write, "write down", "note down", jot, notes, sign, draw, scribble], want: [writing], kinds: [notebook, notepad, sticky notes], source: general}
  - {words: [cut, trim, slice, chop], want: [cutting], source: general}
  - {words: [pop the cap, cap off, pop open, uncork, lid off, get the cap, get the lid, prise off, pry off], kinds: [bottle opener, can opener, corkscrew, knife, screwdriver], source: general}
  - {words: [open], kinds: [bottle opener, can opener, corkscrew, knife, scissors, letter opener, box cutter, utility knife], source: general}
  - {words: [hot, overheated, "cool down", "cool off"], want: [cold], source: general}
  - {words: ["sweet tooth", sugar], want: [sweet], source: general}
  - {words: [cleaned, washed, "a wash", "a clean", "washing", "cleaning", rinsed, "a rinse", rinsing, wiped, "a wipe", wiping, scrubbed, "a scrub", scrubbing, "washing up", "a wipe down", "wiping down"], want: [dirty], source: general, after: [need, needs, needed, wants]}

things:
  # -- drinks ---------------------------------------------------------------------------
  drink: {has: [drinkable], lacks: [edible, sharp, writing, cutting, cleaning], source: general}
  beverage: {is: [drink], source: wordnet}
  soft drink: {is: [drink], lacks: [alcoholic, hot, dairy, spicy, salty], source: general}
  soda: {is: [soft drink], has: [carbonated, sweet], source: general}
  pop: {same: [soda], source: general}
  cola: {is: [soda, mixer], has: [caffeinated], source: general}
  diet cola: {is: [cola], lacks: [sweet], source: general}
  coke: {is: [cola], source: general}
  lemonade: {is: [soft drink], has: [sweet, sour], source: general}
  orange soda: {is: [soda], lacks: [caffeinated], source: general}
  lemon soda: {is: [soda], lacks: [caffeinated], source: general}
  lemon-lime soda: {is: [soda, mixer], lacks: [caffeinated], source: general}
  ginger beer: {is: [soda, mixer], has: [spicy], lacks: [caffeinated, alcoholic], source: general}
  ginger ale: {is: [soda, mixer], lacks: [caffeinated], source: general}
  root beer: {is: [soda], lacks: [alcoholic], source: general}
  tonic water: {is: [soda, mixer], has: [bitter], source: general}
  energy drink: {is: [soft drink], has: [caffeinated, carbonated, sweet], source: general}
  sports drink: {is: [soft drink], has: [sweet], lacks: [caffeinated, carbonated], source: general}
  iced tea: {is: [tea, soft drink], has: [cold, sweet], lacks: [hot], source: general}
  water: {is: [drink], lacks: [caffeinated, sweet, carbonated, alcoholic, spicy, dairy], source: general}
  mineral water: {is: [water], source: general}
  still water: {is: [water], lacks: [carbonated], source: general}
  sparkling water: {is: [water], has: [carbonated], source: general}
  soda water: {is: [water, mixer], has: [carbonated], source: general}
  seltzer: {is: [water], has: [carbonated], source: general}
  juice: {is: [soft drink], has: [sweet], lacks: [caffeinated, carbonated], source: general}
  fruit juice: {is: [juice], source: general}
  orange juice: {is: [juice, mixer], has: [sour], source: general}
  lime juice: {is: [juice, mixer], has: [sour], lacks: [sweet], source: general}
  lemon juice: {is: [juice, mixer], has: [sour], lacks: [sweet], source: general}
  pineapple juice: {is: [juice, mixer], source: general}
  coconut water: {is: [drink], lacks: [caffeinated, carbonated, alcoholic], source: general}
  apple juice: {is: [juice], source: general}
  grape juice: {is: [juice], source: general}
  cranberry juice: {is: [juice, mixer], has: [sour], source: general}
  tomato juice: {is: [juice, mixer], lacks: [sweet], source: general}
  grenadine: {is: [mixer], has: [sweet], lacks: [alcoholic, caffeinated], source: general}
  smoothie: {is: [soft drink], has: [sweet], lacks: [caffeinated, carbonated], source: general}
  milk: {is: [drink], has: [dairy], lacks: [caffeinated, carbonated, alcoholic, spicy, sweet], source: general}
  chocolate milk: {is: [milk], has: [chocolatey, sweet], source: general}
  milkshake: {is: [drink], has: [sweet, cold, dairy], lacks: [caffeinated, carbonated], source: general}
  oat milk: {is: [milk], lacks: [dairy], source: general}
  soy milk: {is: [milk], lacks: [dairy], source: general}
  almond milk: {is: [milk], lacks: [dairy], source: general}
  hot drink: {is: [drink], has: [hot], lacks: [cold], source: general}
  coffee: {is: [hot drink], has: [caffeinated, bitter], lacks: [alcoholic, carbonated], source: general}
  espresso: {is: [coffee], source: general}
  latte: {is: [coffee], source: general}
  cappuccino: {is: [coffee], source: general}
  americano: {is: [coffee], source: general}
  mocha: {is: [coffee], has: [chocolatey, sweet], source: general}
  flat white: {is: [coffee], source: general}
  iced coffee: {is: [coffee], has: [cold], lacks: [hot], source: general}
  cold brew: {is: [coffee], has: [cold], lacks: [hot], source: general}
  decaf: {is: [coffee], lacks: [caffeinated], source: general}
  decaf coffee: {is: [coffee], lacks: [caffeinated], source: general}
  tea: {is: [hot drink], has: [caffeinated], lacks: [alcoholic, carbonated], source: general}
  black tea: {is: [tea], source: general}
  green tea: {is: [tea], source: general}
  earl grey: {is: [tea], source: general}
  chai: {is: [tea], has: [sweet, spicy], source: general}
  herbal tea: {is: [tea], lacks: [caffeinated], source: general}
  peppermint tea: {is: [herbal tea], has: [minty], source: general}
  chamomile tea: {is: [herbal tea], source: general}
  rooibos: {is: [herbal tea], source: general}
  rooibos tea: {is: [herbal tea], source: general}
  mint tea: {is: [herbal tea], has: [minty], source: general}
  camomile tea: {is: [herbal tea], source: general}
  fruit tea: {is: [herbal tea], source: general}
  hibiscus tea: {is: [herbal tea], source: general}
  ginger tea: {is: [herbal tea], source: general}
  lemon and ginger tea: {is: [herbal tea], source: general}
  tisane: {same: [herbal tea], source: general}
  hot chocolate: {is: [hot drink], has: [chocolatey, sweet], source: general}
  cocoa: {is: [hot chocolate], source: wordnet}
  broth: {is: [hot drink], lacks: [sweet, caffeinated], source: general}
  alcoholic drink: {is: [drink], has: [alcoholic], lacks: [caffeinated, dairy], source: general}
  beer: {is: [alcoholic drink], has: [carbonated], lacks: [spicy, salty, sweet], source: general}
  lager: {is: [beer], source: general}
  light beer: {is: [beer], source: general}
  stout: {is: [beer], source: general}
  ipa: {is: [beer], has: [bitter], source: general}
  hard seltzer: {is: [alcoholic drink], has: [carbonated], source: general}
  ale: {is: [beer], source: general}
  cider: {is: [alcoholic drink], has: [carbonated, sweet], source: general}
  wine: {is: [alcoholic drink], source: general}
  red wine: {is: [wine], source: general}
  white wine: {is: [wine], source: general}
  champagne: {is: [wine], has: [carbonated], source: general}
  prosecco: {is: [wine], has: [carbonated], source: general}
  whisky: {is: [spirit], source: general}
  whiskey: {is: [spirit], source: general}
  vodka: {is: [spirit], source: general}
  gin: {is: [spirit], source: general}
  rum: {is: [spirit], source: general}
  tequila: {is: [spirit], source: general}
  mezcal: {is: [spirit], source: general}
  brandy: {is: [spirit], source: general}
  cognac: {is: [brandy], source: general}
  bourbon: {is: [whiskey], source: general}
  scotch: {is: [whisky], source: general}
  vermouth: {is: [wine], source: general}
  port: {is: [wine], has: [sweet], source: general}
  sherry: {is: [wine], source: general}
  sparkling wine: {is: [wine], has: [carbonated], source: general}
  rose wine: {is: [wine], source: general}
  bitters: {is: [alcoholic drink], has: [bitter], lacks: [sweet], source: general}
  sake: {is: [alcoholic drink], source: general}
  kombucha: {is: [soft drink], has: [carbonated, sour], source: general}
  mixer: {is: [soft drink], source: wordnet}
  tonic: {is: [tonic water], source: general}
  irish cream: {is: [liqueur], has: [dairy], source: general}
  liqueur: {is: [alcoholic drink], has: [sweet], source: general}
  spirit: {is: [alcoholic drink], lacks: [carbonated, salty, sour, sweet], source: general}
  # -- food -----------------------------------------------------------------------------
  food: {has: [edible], lacks: [drinkable, writing, cutting, cleaning, sharp], source: general}
  fruit: {is: [food], has: [sweet], lacks: [caffeinated, alcoholic, carbonated, spicy, salty, dairy], source: general}
  apple: {is: [fruit], has: [crunchy, fragile], source: general}
  banana: {is: [fruit], source: general}
  orange: {is: [fruit], has: [sour], source: general}
  lemon: {is: [fruit], has: [sour], lacks: [sweet], source: general}
  lime: {is: [fruit], has: [sour], lacks: [sweet], source: general}
  grapefruit: {is: [fruit], has: [sour], source: general}
  pear: {is: [fruit], source: general}
  peach: {is: [fruit], source: general}
  plum: {is: [fruit], source: general}
  grape: {is: [fruit], source: general}
  grapes: {is: [fruit], source: general}
  strawberry: {is: [fruit], source: general}
  blueberry: {is: [fruit], source: general}
  raspberry: {is: [fruit], source: general}
  cherry: {is: [fruit], source: general}
  mango: {is: [fruit], source: general}
  pineapple: {is: [fruit], source: general}
  kiwi: {is: [fruit], source: general}
  melon: {is: [fruit], source: general}
  watermelon: {is: [fruit], source: general}
  apricot: {is: [fruit], source: general}
  tangerine: {is: [fruit], source: general}
  clementine: {is: [fruit], source: general}
  mandarin: {is: [fruit], source: general}
  avocado: {is: [fruit], lacks: [sweet], source: general}
  vegetable: {is: [food], lacks: [sweet, caffeinated, alcoholic, dairy], source: general}
  carrot: {is: [vegetable], has: [crunchy], source: general}
  tomato: {is: [vegetable], source: general}
  cucumber: {is: [vegetable], source: general}
  potato: {is: [vegetable], source: general}
  onion: {is: [vegetable], source: general}
  garlic: {is: [vegetable], source: general}
  broccoli: {is: [vegetable], source: general}
  lettuce: {is: [vegetable], source: general}
  bell pepper: {is: [vegetable], lacks: [spicy], source: general}
  chili pepper: {is: [vegetable], has: [spicy], source: general}
  chilli: {is: [chili pepper], source: general}
  jalapeno: {is: [chili pepper], source: general}
  jalapeño: {is: [chili pepper], source: general}
  snack: {is: [food], source: general}
  crisps: {is: [snack], has: [crunchy, salty], lacks: [sweet], source: general}
  chips: {is: [snack], has: [crunchy, salty], lacks: [sweet], source: general}
  potato chips: {is: [crisps], source: general}
  jalapeno crisps: {is: [crisps], has: [spicy], source: general}
  jalapeño crisps: {is: [crisps], has: [spicy], source: general}
  jalapeno chips: {is: [chips], has: [spicy], source: general}
  spicy crisps: {is: [crisps], has: [spicy], source: general}
  chili crisps: {is: [crisps], has: [spicy], source: general}
  tortilla chips: {is: [chips], source: general}
  pretzel: {is: [snack], has: [salty], lacks: [sweet], source: general}
  pretzels: {is: [snack], has: [crunchy, salty], lacks: [sweet], source: general}
  popcorn: {is: [snack], has: [crunchy, salty], source: general}
  kettle corn: {is: [popcorn], has: [sweet], source: general}
  olives: {is: [food], has: [salty], lacks: [sweet], source: general}
  beef jerky: {is: [meat], has: [salty], source: general}
  jerky: {is: [beef jerky], has: [chewy], source: general}
  seaweed snack: {is: [snack], has: [salty], source: general}
  rice cakes: {is: [snack], source: general}
  trail mix: {is: [nuts], has: [sweet], source: general}
  mixed nuts: {is: [nuts], source: general}
  cashews: {is: [nuts], source: general}
  pistachios: {is: [nuts], source: general}
  walnuts: {is: [nuts], source: general}
  hazelnuts: {is: [nuts], source: general}
  pecans: {is: [nuts], source: general}
  macadamia nuts: {is: [nuts], source: general}
  nuts: {is: [snack], has: [crunchy, salty], source: general}
  peanuts: {is: [nuts], source: general}
  almonds: {is: [nuts], source: general}
  crackers: {is: [snack], has: [crunchy, salty], source: general}
  cracker: {is: [snack], has: [salty], source: general}
  sweets: {is: [snack], has: [sweet], lacks: [salty], source: general}
  candy: {same: [sweets], source: general}
  chocolate: {is: [sweets], has: [chocolatey], source: general}
  chocolate bar: {is: [chocolate], source: general}
  candy bar: {is: [sweets], source: general}
  gum: {is: [sweets], has: [chewy, minty], source: general}
  chewing gum: {is: [gum], source: general}
  lollipop: {is: [sweets], source: general}
  gummy bears: {is: [gummies], source: general}
  gummies: {is: [sweets], has: [chewy], source: general}
  gummy worms: {is: [gummies], source: general}
  gummy candy: {is: [gummies], source: general}
  jelly beans: {is: [sweets], source: general}
  jelly babies: {is: [sweets], source: general}
  marshmallows: {is: [sweets], has: [chewy], source: general}
  licorice: {is: [sweets], has: [chewy], source: general}
  liquorice: {is: [licorice], source: general}
  toffee: {is: [sweets], has: [chewy], source: general}
  fudge: {is: [sweets], source: general}
  caramel: {is: [sweets], has: [chewy], source: general}
  hard candy: {is: [sweets], source: general}
  sour candy: {is: [sweets], has: [sour], source: general}
  sour sweets: {is: [sweets], has: [sour], source: general}
  cotton candy: {is: [sweets], source: general}
  dark chocolate: {is: [chocolate], has: [bitter], source: general}
  milk chocolate: {is: [chocolate], source: general}
  cookie: {is: [snack], has: [sweet], source: general}
  cookies: {is: [cookie], source: general}
  biscuit: {is: [snack], same: [cookie], has: [sweet], source: general}
  biscuits: {is: [biscuit], source: general}
  cake: {is: [food], has: [sweet], source: general}
  muffin: {is: [cake, pastry], source: general}
  cupcake: {is: [cake], source: general}
  donut: {is: [cake], source: general}
  doughnut: {is: [cake], source: general}
  brownie: {is: [cake], has: [chocolatey], source: general}
  croissant: {is: [pastry], source: general}
  pastry: {is: [food], source: general}
  pastries: {same: [pastry], source: general}
  pain au chocolat: {is: [pastry], has: [sweet], source: general}
  danish: {is: [pastry], has: [sweet], source: general}
  danish pastry: {is: [danish], source: general}
  cinnamon roll: {is: [pastry], has: [sweet], source: general}
  cinnamon bun: {same: [cinnamon roll], source: general}
  eclair: {is: [pastry], has: [sweet], source: general}
  turnover: {is: [pastry], source: general}
  scone: {is: [pastry], source: general}
  puff pastry: {is: [pastry], source: general}
  granola bar: {is: [snack], has: [sweet], source: general}
  snack bar: {is: [snack], has: [sweet], source: general}
  protein bar: {is: [snack], source: general}
  cereal bar: {is: [snack], has: [sweet], source: general}
  energy bar: {is: [snack], has: [sweet], source: general}
  energy gel: {is: [snack], has: [sweet], source: general}
  ice cream: {is: [food], has: [sweet, cold, dairy], lacks: [hot], source: general}
  yogurt: {is: [food], has: [cold, dairy], source: general}
  yoghurt: {is: [yogurt], source: general}
  honey: {is: [sweetener, spread], has: [sticky], source: general}
  jam: {is: [spread], has: [sweet], source: general}
  marmalade: {is: [jam], source: general}
  chocolate spread: {is: [spread], has: [chocolatey, sweet], source: general}
  chocolate hazelnut spread: {is: [chocolate spread], source: general}
  hazelnut spread: {is: [chocolate spread], source: general}
  peanut butter: {is: [spread], has: [salty], source: general}
  margarine: {is: [spread], lacks: [sweet, dairy], source: general}
  sugar: {is: [sweetener], source: general}
  sugar packets: {is: [sugar], source: general}
  stevia: {is: [sweetener], source: general}
  agave syrup: {is: [syrup], source: general}
  artificial sweetener: {is: [sweetener], source: general}
  gravy: {is: [sauce], has: [salty], lacks: [sweet], source: general}  # hot or cold: a state the scene gives
  bread: {is: [food], lacks: [sweet], source: general}
  bread roll: {is: [bread], source: general}
  spread: {is: [food], source: general}
  toast: {is: [bread], has: [crunchy], source: general}
  bagel: {is: [bread], source: general}
  sandwich: {is: [food], source: general}
  cheese: {is: [food], has: [salty, dairy], lacks: [sweet], source: general}
  cream cheese: {is: [cheese], source: general}
  dairy cream: {is: [food], has: [dairy], source: general}
  clotted cream: {is: [dairy cream], source: general}
  whipped cream: {is: [dairy cream], has: [sweet], source: general}
  double cream: {is: [dairy cream], source: general}
  single cream: {is: [dairy cream], source: general}
  sour cream: {is: [dairy cream], source: general}
  egg: {is: [food], lacks: [sweet], source: general}
  flour: {is: [food], lacks: [sweet], source: general}
  butter: {is: [spread], has: [dairy], lacks: [sweet], source: general}
  soup: {is: [food], has: [hot], lacks: [cold, sweet], source: general}
  ice: {has: [cold], lacks: [hot, edible, drinkable, alcoholic, caffeinated, sweet, carbonated, spicy, salty, dairy], source: general}
  ice cubes: {is: [ice], source: general}
  protein shake: {is: [drink], lacks: [alcoholic, caffeinated, carbonated, hot], source: general}
  pizza: {is: [food], source: general}
  pasta: {is: [food], source: general}
  noodles: {is: [food], source: general}
  instant noodles: {is: [noodles], lacks: [sweet], source: general}
  instant ramen: {is: [instant noodles], source: general}
  ramen: {is: [noodles], source: general}
  baked beans: {is: [food], lacks: [crunchy], source: general}
  hummus: {is: [food], lacks: [crunchy], source: general}
  rice: {is: [food], source: general}
  salad: {is: [food], source: general}
  cereal: {is: [food], has: [crunchy], source: general}
  sushi: {is: [food], source: general}
  burrito: {is: [food], source: general}
  curry: {is: [food], has: [spicy], source: general}
  salsa: {is: [sauce], has: [spicy], lacks: [sweet], source: general}
  sauce: {is: [food], source: general}
  condiment: {is: [food], lacks: [caffeinated, alcoholic, carbonated], source: general}
  creamer: {is: [condiment], source: general}
  half-and-half: {is: [dairy cream], source: general}
  hot sauce: {is: [sauce, condiment], has: [spicy], lacks: [sweet], source: general}
  chili sauce: {is: [hot sauce], source: general}
  sriracha: {is: [hot sauce], source: general}
  wasabi: {is: [condiment], has: [spicy], source: general}
  mustard: {is: [sauce, condiment], has: [spicy], lacks: [sweet], source: general}
  ketchup: {is: [sauce, condiment], has: [sweet], lacks: [spicy], source: general}
  barbecue sauce: {is: [sauce, condiment], has: [sweet], source: general}
  bbq sauce: {same: [barbecue sauce], source: general}
  relish: {is: [condiment], has: [sweet, sour], source: general}
  pickle relish: {is: [relish], source: general}
  pickles: {is: [condiment], has: [sour, salty], source: general}
  meat: {is: [food], lacks: [sweet], source: general}
  ham: {is: [meat], has: [salty], source: general}
  turkey: {is: [meat], source: general}
  sliced turkey: {is: [turkey], source: general}
  chicken: {is: [meat], source: general}
  salami: {is: [meat], has: [salty], source: general}
  bacon: {is: [meat], has: [salty], source: general}
  sausage: {is: [meat], source: general}
  hot dog: {is: [sausage], source: general}
  hot dogs: {is: [hot dog], source: general}
  burger patties: {is: [meat], source: general}
  bun: {is: [bread], source: general}
  buns: {is: [bun], source: general}
  corn: {is: [vegetable], source: general}
  cooking oil: {is: [condiment], lacks: [spicy, sweet], source: general}
  vegetable oil: {is: [cooking oil], source: general}
  sunflower oil: {is: [cooking oil], source: general}
  mayonnaise: {is: [sauce, condiment], lacks: [spicy, sweet], source: general}
  soy sauce: {is: [sauce, condiment], has: [salty], lacks: [sweet], source: general}
  vinegar: {is: [condiment], has: [sour], lacks: [sweet], source: general}
  olive oil: {is: [cooking oil], source: general}
  seasoning: {is: [condiment], lacks: [sweet], source: general}
  salt: {is: [seasoning], has: [salty], lacks: [drinkable], source: general}
  pepper: {is: [seasoning], has: [spicy], source: general}
  spice: {is: [seasoning], source: general}
  herbs: {is: [seasoning], lacks: [sweet], source: general}
  dried herbs: {is: [herbs], source: general}
  mixed herbs: {is: [herbs], source: general}
  cinnamon: {is: [spice], lacks: [spicy], source: general}
  paprika: {is: [spice], source: general}
  smoked paprika: {is: [paprika], source: general}
  oregano: {is: [herbs], lacks: [spicy], source: general}
  basil: {is: [herbs], lacks: [spicy], source: general}
  thyme: {is: [herbs], lacks: [spicy], source: general}
  rosemary: {is: [herbs], lacks: [spicy], source: general}
  parsley: {is: [herbs], lacks: [spicy], source: general}
  dill: {is: [herbs], lacks: [spicy], source: general}
  bay leaves: {is: [herbs], lacks: [spicy], source: general}
  cumin: {is: [spice], source: general}
  turmeric: {is: [spice], source: general}
  nutmeg: {is: [spice], lacks: [spicy], source: general}
  cloves: {is: [spice], source: general}
  ginger: {is: [spice], has: [spicy], source: general}
  garlic powder: {is: [spice], lacks: [spicy, sweet], source: general}
  onion powder: {is: [spice], lacks: [spicy, sweet], source: general}
  chili powder: {is: [spice], has: [spicy], source: general}
  chilli powder: {is: [chili powder], source: general}
  chili flakes: {is: [spice], has: [spicy], source: general}
  chilli flakes: {is: [chili flakes], source: general}
  red pepper flakes: {is: [chili flakes], source: general}
  cayenne: {is: [spice], has: [spicy], source: general}
  cayenne pepper: {is: [cayenne], source: general}
  curry powder: {is: [spice], has: [spicy], source: general}
  vanilla: {is: [spice], lacks: [spicy], source: general}
  vanilla extract: {is: [vanilla], source: general}
  sugar cubes: {is: [sugar], source: general}
  brown sugar: {is: [sugar], source: general}
  sweetener: {is: [food], has: [sweet], source: general}
  syrup: {is: [sweetener], has: [sticky], source: general}
  maple syrup: {is: [syrup], source: general}
  black pepper: {is: [pepper], source: general}
  mints: {is: [sweets], has: [minty], source: general}
  # -- writing and office ---------------------------------------------------------------
  writing implement: {has: [writing], lacks: [edible, drinkable, cleaning, cutting, dirty], source: wordnet}
  pen: {is: [writing implement], source: general}
  ballpoint pen: {is: [pen], source: general}
  ballpoint: {is: [pen], source: general}
  fountain pen: {is: [pen], source: general}
  gel pen: {is: [pen], source: general}
  pencil: {is: [writing implement], source: general}
  colored pencil: {is: [pencil], source: general}
  marker: {is: [writing implement], source: general}
  felt-tip pen: {is: [marker], source: general}
  felt tip: {is: [marker], source: general}
  permanent marker: {is: [marker], source: general}
  whiteboard marker: {is: [marker], source: general}
  highlighter: {is: [marker], source: general}
  crayon: {is: [writing implement], source: general}
  chalk: {is: [writing implement], source: general}
  stylus: {is: [writing implement], source: general}
  office supply: {lacks: [edible, drinkable, cleaning, fragrant], source: general}
  notebook: {is: [office supply], lacks: [writing, cutting, sharp], source: general}
  notepad: {is: [office supply], lacks: [writing, cutting, sharp], source: general}
  paper: {is: [office supply], lacks: [writing, sharp], source: general}
  sticky notes: {is: [office supply], has: [sticky], lacks: [writing], source: general}
  sticky note pad: {is: [sticky notes], source: general}
  label: {is: [office supply], has: [sticky], lacks: [writing], source: general}
  labels: {is: [label], source: general}
  post-it: {is: [office supply], has: [sticky], lacks: [writing], source: general}
  envelope: {is: [office supply], source: general}
  stapler: {is: [office supply], lacks: [writing, cutting], source: general}
  staples: {is: [office supply], has: [sharp], source: general}
  paper clip: {is: [office supply], lacks: [writing, cutting], source: general}
  tape: {is: [office supply], has: [sticky], lacks: [writing, cutting, sharp], source: general}
  tape roll: {is: [tape], source: general}
  glue: {is: [office supply], has: [sticky], lacks: [writing, cutting, sharp], source: general}
  glue stick: {is: [glue], source: general}
  glue gun: {is: [office supply, heat source], has: [sticky], source: general}
  air freshener: {has: [fragrant], lacks: [edible, drinkable, writing, cutting], source: general}
  scented candle: {is: [candle], has: [fragrant], source: general}
  incense: {has: [fragrant], lacks: [edible, drinkable, writing, cutting], source: general}
  flowers: {has: [fragrant], lacks: [edible, drinkable, writing, cutting], source: general}
  essential oil: {has: [fragrant], lacks: [edible, drinkable], source: general}
  duct tape: {is: [tape], source: general}
  masking tape: {is: [tape], source: general}
  washi tape: {is: [tape], source: general}
  double-sided tape: {is: [tape], source: general}
  velcro: {lacks: [edible, drinkable, writing, cutting], source: general}  # hooks and loops fasten; no adhesive
  lint roller: {has: [sticky, cleaning], lacks: [edible, drinkable, writing, cutting, sharp], source: general}
  eraser: {is: [office supply], lacks: [writing, cutting, sharp], source: general}
  ruler: {is: [office supply], lacks: [writing, sharp], source: general}
  calculator: {is: [office supply], lacks: [writing, cutting, sharp], source: general}
  hole punch: {is: [office supply], lacks: [writing], source: general}
  thumbtack: {is: [office supply], has: [sharp], lacks: [writing, cutting], source: general}
  pushpin: {is: [thumbtack], source: general}
  drawing pin: {is: [thumbtack], source: general}
  pin: {has: [sharp], lacks: [edible, drinkable, writing, cutting], source: general}
  needle: {has: [sharp], lacks: [edible, drinkable, writing, cutting], source: general}
  safety pin: {is: [pin], source: general}
  syringe: {is: [first aid supply], has: [sharp], lacks: [edible, drinkable, writing, cutting], source: general}
  lancet: {is: [first aid supply], has: [sharp], lacks: [edible, drinkable, writing, cutting], source: general}
  pencil sharpener: {is: [office supply], lacks: [writing], source: general}
  book: {is: [office supply], has: [reading], lacks: [writing, cutting, sharp], source: general}
  textbook: {is: [book], source: general}
  workbook: {is: [book], source: general}
  novel: {is: [book], source: general}
  diary: {is: [book], source: general}
  journal: {is: [book], source: general}
  folder: {is: [office supply], lacks: [writing, cutting, sharp], source: general}
  binder: {is: [office supply], lacks: [writing, cutting, sharp], source: general}
  e-reader: {is: [device], has: [reading], source: general}
  magazine: {is: [book], source: general}
  newspaper: {is: [book], source: general}
  letter opener: {is: [office supply], has: [sharp, cutting], source: general}
  # -- cutting tools ------------------------------------------------------------------
  cutting tool: {is: [tool], has: [cutting, sharp], lacks: [edible, drinkable, writing, cleaning], source: general}
  knife: {is: [cutting tool, utensil], source: general}
  table knife: {is: [knife, cutlery], source: general}
  kitchen knife: {is: [knife], source: general}
  bread knife: {is: [knife], source: general}
  chef's knife: {is: [knife], source: general}
  paring knife: {is: [knife], source: general}
  steak knife: {is: [knife, cutlery], source: general}
  butter knife: {is: [knife, cutlery], lacks: [sharp], source: general}
  pocket knife: {is: [knife], source: general}
  utility knife: {is: [cutting tool], source: general}
  box cutter: {is: [utility knife], source: general}
  craft knife: {is: [cutting tool], source: general}
  scalpel: {is: [cutting tool], source: general}
  scissors: {is: [cutting tool], source: general}
  shears: {is: [scissors], source: general}
  razor blade: {is: [razor], source: general}
  blade: {is: [cutting tool], source: general}
  saw: {is: [cutting tool], source: general}
  hacksaw: {is: [saw], source: general}
  cleaver: {is: [knife], source: general}
  peeler: {is: [cutting tool], source: general}
  grater: {is: [cutting tool], source: general}
  pizza cutter: {is: [cutting tool], source: general}
  nail clippers: {is: [cutting tool], source: general}
  nail clipper: {is: [nail clippers], source: general}
  nail scissors: {is: [scissors], source: general}
  wire cutters: {is: [cutting tool], source: general}
  wire strippers: {is: [tool], has: [cutting], source: general}
  # -- cleaning -----------------------------------------------------------------------
  cleaning product: {same: [cleaning supply], source: general}
  cleaner: {is: [cleaning supply], source: general}
  cleaning supply: {has: [cleaning], lacks: [edible, drinkable, writing, cutting, sharp], source: general}
  napkin: {is: [cleaning supply], lacks: [fragrant], source: general}
  paper towel: {is: [cleaning supply], lacks: [fragrant], source: general}
  kitchen roll: {is: [paper towel], source: general}
  tissue: {is: [cleaning supply], lacks: [fragrant], source: general}
  tissues: {is: [tissue], source: general}
  wet wipe: {is: [cleaning supply], source: general}
  wet wipes: {is: [wet wipe], source: general}
  wipes: {is: [wet wipe], source: general}
  baby wipes: {is: [wet wipe], source: general}
  towel: {is: [cleaning supply], has: [soft], lacks: [fragrant], source: general}
  hand towel: {is: [towel], source: general}
  tea towel: {is: [towel], source: general}
  dish towel: {is: [towel], source: general}
  washcloth: {is: [cleaning supply], source: general}
  cloth: {is: [cleaning supply], has: [soft], lacks: [fragrant], source: general}
  muslin cloth: {is: [cloth], source: general}
  muslin: {is: [cloth], source: general}
  rag: {is: [cleaning supply], source: general}
  dishcloth: {is: [cleaning supply], source: general}
  microfiber cloth: {is: [cloth], source: general}
  sponge: {is: [cleaning supply], has: [soft], lacks: [fragrant], source: general}
  scouring pad: {is: [scrubber], source: general}
  scrub pad: {is: [scouring pad], source: general}
  steel wool: {is: [scrubber], source: general}
  scrubbing brush: {is: [scrub brush], source: general}
  scrubber: {is: [cleaning supply], source: general}
  brush: {is: [cleaning supply], source: general}
  scrub brush: {is: [brush], source: general}
  dish brush: {is: [brush], source: general}
  soap: {is: [cleaning supply], has: [fragrant], source: general}
  hand soap: {is: [soap], source: general}
  dish soap: {is: [soap], source: general}
  washing-up liquid: {is: [soap], source: general}
  detergent: {is: [cleaning supply], has: [fragrant], source: general}
  laundry detergent: {is: [detergent], source: general}
  dishwasher pods: {is: [detergent], source: general}
  dishwasher tablets: {is: [detergent], source: general}
  fabric softener: {has: [fragrant], lacks: [edible, drinkable, writing, cutting, sharp], source: general}
  dryer sheets: {is: [fabric softener], source: general}
  hand sanitizer: {is: [cleaning supply], source: general}
  sanitizer: {is: [cleaning supply], source: general}
  spray cleaner: {is: [cleaning supply], source: general}
  cleaning spray: {is: [cleaning supply], source: general}
  bleach: {is: [cleaning supply], source: general}
  shampoo: {is: [soap], source: general}
  body wash: {is: [soap], source: general}
  # -- bathroom -----------------------------------------------------------------------
  toiletry: {lacks: [edible, drinkable, writing, cutting, cleaning], source: wordnet}
  toothbrush: {is: [toiletry], lacks: [sharp, cleaning], source: general}
  toothpaste: {is: [toiletry], lacks: [sharp, cleaning], has: [minty], source: general}
  comb: {is: [toiletry], lacks: [cleaning], source: general}
  hairbrush: {is: [toiletry], lacks: [cleaning], source: general}
  deodorant: {is: [toiletry], has: [fragrant], source: general}
  lotion: {is: [toiletry], has: [moisturising, soft, fragrant], source: general}
  hand cream: {is: [lotion], has: [moisturising], source: general}
  sunscreen: {is: [toiletry], has: [moisturising], source: general}
  lip balm: {is: [toiletry], has: [moisturising], source: general}
  mouthwash: {is: [toiletry], lacks: [drinkable], has: [minty], source: general}
  floss: {is: [toiletry], source: general}
  dental floss: {same: [floss], source: general}
  cotton swab: {is: [toiletry], has: [cleaning], source: general}
  cotton swabs: {is: [cotton swab], source: general}
  cotton buds: {is: [cotton swab], source: general}
  cotton pads: {is: [toiletry], has: [cleaning], source: general}
  cotton balls: {is: [toiletry], has: [soft, cleaning], source: general}
  cotton wool: {is: [toiletry], has: [soft, cleaning], source: general}
  shaving foam: {is: [toiletry], source: general}
  shaving cream: {is: [shaving foam], source: general}
  shaving gel: {is: [shaving foam], source: general}
  aftershave: {is: [perfume], source: general}
  tweezers: {is: [toiletry], has: [sharp], source: general}
  nail file: {is: [toiletry], source: general}
  perfume: {is: [toiletry], has: [fragile, fragrant], lacks: [drinkable], source: general}
  cologne: {is: [perfume], source: general}
  eau de toilette: {is: [perfume], source: general}
  body spray: {is: [toiletry], has: [fragrant], source: general}
  hairspray: {is: [toiletry], source: general}
  hair spray: {is: [hairspray], source: general}
  hair gel: {is: [toiletry], source: general}
  hair clip: {is: [toiletry], source: general}
  bobby pins: {is: [hair clip], source: general}
  insect repellent: {lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  insecticide: {lacks: [edible, drinkable, writing, cutting, cleaning, soft], source: general}
  neem oil: {is: [insecticide], source: general}
  soil: {lacks: [edible, drinkable, writing, cutting, cleaning, sharp, fragrant, soft], source: general}
  potting soil: {is: [soil], source: general}
  compost: {is: [soil], source: general}
  fertilizer: {lacks: [edible, drinkable, writing, cutting, cleaning, sharp, fragrant, soft], source: general}
  plant food: {is: [fertilizer], source: general}
  garden tool: {is: [tool], source: general}
  trowel: {is: [garden tool], lacks: [cutting], source: general}
  pruners: {is: [garden tool], has: [sharp, cutting], source: general}
  secateurs: {same: [pruners], source: general}
  bug spray: {is: [insect repellent], source: general}
  mosquito repellent: {is: [insect repellent], source: general}
  dry shampoo: {is: [toiletry], source: general}
  mirror: {lacks: [edible, drinkable, writing, cutting, cleaning], has: [fragile], source: general}
  jewellery box: {is: [container], source: general}
  jewelry box: {is: [jewellery box], source: general}
  sleep mask: {is: [sleep aid], source: general}
  eye mask: {same: [sleep mask], source: general}
  floss picks: {is: [floss], source: general}
  # -- tableware and kitchen -------------------------------------------------------------
  tableware: {lacks: [edible, drinkable, writing, cleaning], source: wordnet}
  container: {lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  cup: {is: [tableware, container], source: general}
  teacup: {is: [cup], has: [fragile], source: general}
  mug: {is: [tableware, container], source: general}
  glass: {is: [tableware, container, glassware], has: [fragile], source: general}
  wine glass: {is: [glass], source: general}
  tumbler: {is: [glass], source: general}
  plate: {is: [tableware], source: general}
  saucer: {is: [tableware], source: general}
  bowl: {is: [tableware, container], source: general}
  fork: {is: [cutlery], lacks: [cutting], source: general}
  spoon: {is: [cutlery], lacks: [cutting, sharp], source: general}
  teaspoon: {is: [spoon], source: general}
  chopsticks: {is: [cutlery], lacks: [cutting, sharp], source: general}
  straw: {is: [tableware], source: general}
  bottle opener: {is: [kitchen tool], source: general}
  bar tool: {is: [kitchen tool], source: general}
  jigger: {is: [bar tool, measuring cup], source: general}
  cocktail shaker: {is: [bar tool, container], source: general}
  muddler: {is: [bar tool], source: general}
  bar spoon: {is: [bar tool, spoon], source: general}
  shot glass: {is: [glass], source: general}
  sharpener: {same: [pencil sharpener], source: general}
  knife sharpener: {is: [kitchen tool], source: general}
  corkscrew: {is: [kitchen tool], has: [sharp], source: general}
  can opener: {is: [kitchen tool], source: general}
  kitchen tool: {is: [utensil], lacks: [edible, drinkable, writing, cleaning, fragrant], source: general}
  utensil: {lacks: [edible, drinkable, writing, fragrant], source: wordnet}
  cutlery: {is: [tableware, utensil], source: general}
  silverware: {same: [cutlery], source: general}
  flatware: {same: [cutlery], source: general}
  lid: {is: [kitchen tool], lacks: [sharp, cutting], source: general}
  spatula: {is: [kitchen tool], lacks: [sharp, cutting], source: general}
  whisk: {is: [kitchen tool], lacks: [sharp, cutting], source: general}
  ladle: {is: [kitchen tool], lacks: [sharp, cutting], source: general}
  tongs: {is: [kitchen tool], lacks: [sharp, cutting], source: general}
  rolling pin: {is: [kitchen tool], lacks: [sharp, cutting], source: general}
  cutting board: {is: [kitchen tool], lacks: [sharp, cutting], source: general}
  chopping board: {is: [cutting board], source: general}
  pot: {is: [container], source: general}
  pan: {is: [container], source: general}
  kettle: {is: [container], source: general}
  teapot: {is: [container], has: [fragile], source: general}
  jug: {is: [container], source: general}
  pitcher: {is: [jug], source: general}
  french press: {is: [container], source: general}
  jar: {is: [container], source: general}
  vase: {is: [container], has: [fragile], source: general}
  bottle: {is: [container], source: general}
  can: {is: [container], source: general}
  box: {is: [container], source: general}
  carton: {is: [container], source: general}
  thermos: {is: [container], source: general}
  cooler: {is: [container], source: general}
  flask: {is: [container], source: general}
  lunchbox: {is: [box], source: general}
  shoebox: {is: [box], source: general}
  matchbox: {is: [box], source: general}
  toolbox: {is: [box], source: general}
  breadbox: {is: [box], source: general}
  pillbox: {is: [box], source: general}
  tupperware: {is: [container], source: general}
  tray: {is: [tableware], source: general}
  coaster: {is: [tableware], source: general}
  placemat: {is: [tableware], source: general}
  lighter: {is: [heat source], lacks: [edible, drinkable, writing, cutting], source: general}
  matches: {lacks: [edible, drinkable, writing, cutting], source: general}
  kitchen utensil: {is: [kitchen tool], source: wordnet}
  measuring cup: {is: [kitchen utensil], source: general}
  measuring spoon: {is: [kitchen utensil], source: general}
  wooden spoon: {is: [kitchen utensil, spoon], source: general}
  # -- medicine and first aid ----------------------------------------------------------
  medicine: {lacks: [drinkable, writing, cutting, cleaning, sharp], source: general}
  painkiller: {is: [medicine], source: general}
  pain reliever: {same: [painkiller], source: general}
  ibuprofen: {is: [painkiller], source: general}
  acetaminophen: {is: [painkiller], source: general}
  paracetamol: {is: [painkiller], source: general}
  aspirin: {is: [painkiller], source: general}
  antacid: {is: [medicine], source: general}
  antacid tablets: {is: [antacid], source: general}
  stomach medicine: {same: [antacid], source: general}
  allergy medicine: {is: [medicine], source: general}
  antihistamine: {is: [allergy medicine], source: general}
  epinephrine injector: {is: [medicine], source: general}
  epipen: {is: [epinephrine injector], source: general}
  decongestant: {is: [medicine], source: general}
  vaporub: {is: [decongestant], source: general}
  vapor rub: {is: [vaporub], source: general}
  vapour rub: {is: [vaporub], source: general}
  pills: {is: [medicine], source: general}
  tablets: {same: [pills], source: general}
  muscle rub: {is: [medicine], has: [minty], lacks: [edible], source: general}
  infant pain reliever: {is: [painkiller], source: general}
  capsules: {same: [pills], source: general}
  allergy pills: {is: [allergy medicine, pills], source: general}
  allergy tablets: {is: [allergy pills], source: general}
  ear drops: {is: [medicine], source: general}
  heating pad: {is: [first aid supply], has: [hot], source: general}
  heat pack: {is: [heating pad], source: general}
  elastic bandage: {is: [bandage], source: general}
  medical tape: {is: [first aid supply], has: [sticky], source: general}
  sewing kit: {lacks: [edible, drinkable, writing], source: general}
  cold medicine: {is: [medicine], source: general}
  cough syrup: {is: [cold medicine], source: general}
  cough drops: {is: [cold medicine], source: general}
  sleep aid: {lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  melatonin: {is: [sleep aid, medicine], source: general}
  sleeping pills: {is: [sleep aid, medicine], source: general}
  white noise machine: {is: [sleep aid, device], source: general}
  vitamins: {is: [medicine], source: general}
  first aid supply: {lacks: [edible, drinkable, writing, cleaning], source: general}
  bandage: {is: [first aid supply], source: general}
  adhesive bandage: {is: [bandage], has: [sticky], source: general}
  bandages: {is: [bandage], source: general}
  plaster: {same: [bandage], source: general}
  plasters: {is: [bandage], has: [sticky], source: general}
  gauze: {is: [bandage], source: general}
  gauze pads: {is: [gauze], source: general}
  antiseptic: {is: [first aid supply], has: [cleaning], source: general}
  antiseptic wipes: {is: [antiseptic, wet wipe], source: general}
  alcohol wipes: {is: [antiseptic wipes], source: general}
  alcohol swabs: {is: [antiseptic wipes], source: general}
  iodine: {is: [antiseptic], source: general}
  antiseptic cream: {is: [antiseptic, first aid cream], source: general}
  disinfectant: {is: [cleaning supply], source: general}  # for surfaces; an antiseptic is for skin
  hydrogen peroxide: {is: [antiseptic], source: general}
  rubbing alcohol: {is: [antiseptic], lacks: [drinkable], source: general}
  first aid cream: {is: [first aid supply], source: general}
  antibiotic ointment: {is: [first aid cream, antiseptic], source: general}
  ointment: {is: [first aid cream], source: general}
  aloe vera: {is: [first aid cream], has: [moisturising], source: general}
  thermometer: {is: [first aid supply], source: general}
  moisturizer: {is: [toiletry], has: [moisturising], source: general}
  moisturiser: {same: [moisturizer], source: general}
  body lotion: {is: [lotion], source: general}
  face cream: {is: [moisturizer], source: general}
  petroleum jelly: {is: [toiletry], has: [moisturising], source: general}
  body butter: {is: [moisturizer], source: general}
  conditioner: {is: [toiletry], source: general}
  hair tie: {is: [toiletry], lacks: [fragrant], source: general}
  scrunchie: {is: [hair tie], source: general}
  hair band: {same: [hair tie], source: general}
  hair elastic: {is: [hair tie], source: general}
  # -- toys ---------------------------------------------------------------------------
  toy: {lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  soft toy: {is: [toy], has: [soft], source: general}
  stuffed animal: {is: [soft toy], source: general}
  stuffed toy: {is: [soft toy], source: general}
  plush toy: {is: [soft toy], source: general}
  plushie: {is: [soft toy], source: general}
  cuddly toy: {is: [soft toy], source: general}
  teddy bear: {is: [soft toy], source: general}
  teddy: {is: [teddy bear], source: general}
  baby toy: {is: [toy], source: general}
  rattle: {is: [baby toy], source: general}
  teether: {is: [baby toy], source: general}
  teething ring: {is: [teether], source: general}
  pet toy: {is: [toy], source: general}
  dog toy: {is: [pet toy], source: general}
  cat toy: {is: [pet toy], source: general}
  chew toy: {is: [dog toy], source: general}
  squeaky toy: {is: [dog toy], source: general}
  rope toy: {is: [dog toy], source: general}
  catnip mouse: {is: [cat toy], source: general}
  catnip toy: {is: [cat toy], source: general}
  feather wand: {is: [cat toy], source: general}
  ball: {is: [toy], source: general}
  tennis ball: {is: [ball], source: general}
  bouncy ball: {is: [ball], source: general}
  frisbee: {is: [toy], source: general}
  doll: {is: [toy], source: general}
  action figure: {is: [toy], source: general}
  toy car: {is: [toy], source: general}
  building blocks: {is: [toy], source: general}
  lego: {is: [toy], source: general}
  jigsaw puzzle: {is: [toy], source: general}
  puzzle: {is: [toy], source: general}
  yo-yo: {is: [toy], source: general}
  playing cards: {is: [toy], source: general}
  dice: {is: [toy], source: general}
  # -- cooking and camping ------------------------------------------------------------
  oven mitt: {is: [kitchen tool], has: [soft], source: general}
  oven glove: {same: [oven mitt], source: general}
  oven gloves: {is: [oven mitt], source: general}
  pot holder: {is: [kitchen tool], source: general}
  trivet: {is: [kitchen tool], source: general}
  skewer: {is: [kitchen tool], has: [sharp], source: general}
  cooking spray: {is: [cooking oil], source: general}
  baking paper: {is: [kitchen tool], lacks: [sharp], source: general}
  parchment paper: {same: [baking paper], source: general}
  aluminium foil: {is: [kitchen tool], source: general}
  cling film: {is: [kitchen tool], source: general}
  stove: {is: [appliance], has: [hot], source: general}  # a heat source: among what may burn you
  heat source: {lacks: [edible, drinkable, cleaning], source: general}  # may be hot; the scene says when
  bunsen burner: {is: [heat source], lacks: [writing, cutting, soft], source: general}
  hot plate: {is: [appliance], source: general}
  clothes iron: {is: [appliance], source: general}
  camping stove: {is: [stove], source: general}
  portable stove: {is: [stove], source: general}
  appliance: {lacks: [edible, drinkable, writing, cutting, cleaning, sharp, fragrant, soft], source: general}
  toaster: {is: [appliance], source: general}
  coffee maker: {is: [appliance], source: general}
  coffee machine: {same: [coffee maker], source: general}
  sewing machine: {is: [appliance], source: general}
  kitchen timer: {is: [device], source: general}
  timer: {is: [device], source: general}
  microwave: {is: [appliance], source: general}
  blender: {is: [appliance], source: general}
  grill: {is: [appliance], source: general}
  fuel: {lacks: [edible, drinkable, writing, cutting, cleaning, sharp], source: general}
  gas canister: {is: [fuel], source: general}
  lighter fluid: {is: [fuel], source: general}
  charcoal: {is: [fuel], source: general}
  firewood: {is: [fuel], source: general}
  string: {lacks: [edible, drinkable, writing, cutting, sharp, cleaning], source: general}
  twine: {is: [string], source: general}
  rope: {is: [string], source: general}
  ribbon: {is: [string], source: general}
  rubber band: {lacks: [edible, drinkable, writing, cutting, sharp, cleaning], source: general}
  rubber bands: {is: [rubber band], source: general}
  elastic band: {same: [rubber band], source: general}
  zip ties: {lacks: [edible, drinkable, writing, cutting, sharp, cleaning], source: general}
  cable ties: {same: [zip ties], source: general}
  citronella candle: {is: [insect repellent, candle], source: general}
  mosquito coil: {is: [insect repellent], source: general}
  # -- electronics and lights --------------------------------------------------------
  device: {lacks: [edible, drinkable, writing, cutting, cleaning, sharp, fragrant, soft], source: general}
  flashlight: {is: [device, light], source: general}
  torch: {same: [flashlight], source: general}
  headlamp: {is: [flashlight], source: general}
  watering can: {lacks: [edible, drinkable, writing, cutting], source: general}
  spray: {lacks: [writing, cutting], source: general}
  spray bottle: {is: [spray, bottle], source: general}
  head torch: {is: [headlamp], source: general}
  lamp: {is: [device, light], source: general}
  light: {lacks: [cleaning], source: general}
  lantern: {is: [lamp], source: general}
  candle: {is: [light, heat source], lacks: [edible, drinkable, writing, cutting], source: general}
  torchlight: {same: [flashlight], source: general}
  battery: {is: [device], source: general}
  batteries: {is: [battery], source: general}
  charger: {is: [device], source: general}
  power bank: {is: [charger], source: general}
  cable: {is: [device], source: general}
  charging cable: {is: [cable], source: general}
  laptop: {is: [device], has: [fragile], source: general}
  computer: {is: [device], source: general}
  tablet: {is: [device], has: [fragile], source: general}
  keyboard: {is: [device], source: general}
  mouse: {is: [device], source: general}
  game controller: {is: [device], source: general}
  controller: {is: [device], source: general}
  camera: {is: [device], has: [fragile], source: general}
  clock: {is: [device], source: general}
  alarm clock: {is: [clock], source: general}
  watch: {is: [device], source: general}
  soldering iron: {is: [tool, heat source], source: general}
  solder: {is: [tool], source: general}
  tyre gauge: {is: [tool], source: general}
  tire gauge: {same: [tyre gauge], source: general}
  tire pressure gauge: {is: [tyre gauge], source: general}
  tyre pressure gauge: {is: [tyre gauge], source: general}
  pressure gauge: {same: [tyre gauge], source: general}
  pump: {is: [tool], source: general}
  bucket: {is: [container], source: general}
  motor oil: {is: [lubricant], source: general}
  antifreeze: {lacks: [edible, drinkable, cleaning], source: general}
  washer fluid: {has: [cleaning], lacks: [edible, drinkable], source: general}
  windshield washer fluid: {is: [washer fluid], source: general}
  car wash soap: {is: [soap], source: general}
  seam ripper: {is: [tool], has: [sharp, cutting], source: general}
  thimble: {lacks: [edible, drinkable, writing, cutting, sharp], source: general}
  thread: {lacks: [edible, drinkable, writing, cutting, sharp, cleaning], source: general}
  fabric: {lacks: [edible, drinkable, writing, cutting, sharp], source: general}
  pincushion: {lacks: [edible, drinkable, writing, cutting], source: general}
  blanket: {has: [soft], lacks: [edible, drinkable, writing, cutting, sharp, cleaning], source: general}
  pillow: {has: [soft], lacks: [edible, drinkable, writing, cutting, sharp, cleaning], source: general}
  cushion: {same: [pillow], source: general}
  scarf: {is: [clothing], has: [soft], lacks: [edible, drinkable, writing, cutting, sharp], source: general}
  socks: {is: [clothing], has: [soft], lacks: [edible, drinkable, writing, cutting, sharp, cleaning], source: general}
  slippers: {is: [clothing], has: [soft], lacks: [edible, drinkable, writing, cutting, sharp], source: general}
  bib: {is: [baby supply], has: [soft], source: general}
  burp cloth: {is: [cloth, baby supply], source: general}
  throw: {same: [blanket], source: general}
  sweater: {is: [clothing], has: [soft], lacks: [edible, drinkable, writing, cutting, sharp, cleaning], source: general}
  jumper: {same: [sweater], source: general}
  hoodie: {is: [sweater], source: general}
  clothing: {lacks: [edible, drinkable, writing, cutting, sharp], source: general}
  clothes: {same: [clothing], source: general}
  onesie: {is: [clothing, baby supply], has: [soft], source: general}
  t-shirt: {is: [clothing], source: general}
  shirt: {is: [clothing], source: general}
  pajamas: {is: [clothing], has: [soft], source: general}
  pyjamas: {same: [pajamas], source: general}
  jacket: {is: [clothing], source: general}
  coat: {is: [clothing], source: general}
  jeans: {is: [clothing], source: general}
  trousers: {is: [clothing], source: general}
  shorts: {is: [clothing], source: general}
  dress: {is: [clothing], source: general}
  skirt: {is: [clothing], source: general}
  leggings: {is: [clothing], source: general}
  hat: {is: [clothing], source: general}
  beanie: {is: [hat], source: general}
  shoes: {is: [clothing], source: general}
  sneakers: {is: [shoes], source: general}
  trainers: {same: [sneakers], source: general}
  boots: {is: [shoes], source: general}
  sandals: {is: [shoes], source: general}
  flip-flops: {is: [sandals], source: general}
  swimsuit: {is: [clothing], source: general}
  gloves: {is: [protective gear], source: general}
  work gloves: {is: [gloves], source: general}
  protective gear: {lacks: [edible, drinkable, writing, cutting, sharp, cleaning], source: general}
  safety glasses: {is: [protective gear], source: general}
  goggles: {same: [safety glasses], source: general}
  safety goggles: {is: [safety glasses], source: general}
  ear plugs: {is: [protective gear, sleep aid], source: general}
  earplugs: {is: [ear plugs], source: general}
  dust mask: {is: [protective gear], source: general}
  face mask: {is: [protective gear], source: general}
  eye drops: {is: [medicine], source: general}
  first aid kit: {is: [first aid supply], source: general}
  ice pack: {is: [first aid supply], has: [cold], lacks: [hot], source: general}
  cold pack: {same: [ice pack], source: general}
  anti-itch cream: {is: [first aid cream], source: general}
  hydrocortisone cream: {is: [anti-itch cream], source: general}
  makeup: {is: [toiletry], lacks: [fragrant], source: general}
  mascara: {is: [makeup], source: general}
  lipstick: {is: [makeup], source: general}
  lip gloss: {is: [makeup], source: general}
  eyeliner: {is: [makeup], lacks: [writing], source: general}
  eyebrow pencil: {is: [makeup], lacks: [writing], source: general}
  eyeshadow: {is: [makeup], source: general}
  eyeshadow palette: {is: [eyeshadow], source: general}
  foundation: {is: [makeup], source: general}
  concealer: {is: [makeup], source: general}
  blush: {is: [makeup], source: general}
  nail polish: {is: [makeup], lacks: [drinkable], source: general}
  makeup brush: {is: [makeup], source: general}
  razor: {is: [cutting tool, toiletry], source: general}
  binder clip: {is: [office supply], source: general}
  clip: {is: [office supply], source: general}
  lubricant: {lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  circuit board: {lacks: [edible, drinkable, writing, cutting, cleaning, soft, fragrant], source: general}
  bungee cord: {lacks: [edible, drinkable, writing, cutting, cleaning, sharp, fragrant], source: general}
  padlock: {lacks: [edible, drinkable, writing, cutting, cleaning, sharp, fragrant, soft], source: general}
  chain oil: {is: [lubricant], source: general}
  machine oil: {is: [lubricant], source: general}
  bike oil: {is: [lubricant], source: general}
  sewing machine oil: {is: [machine oil], source: general}
  oil can: {is: [lubricant], source: general}
  headphones: {lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  headset: {is: [headphones], source: general}
  webcam: {is: [device], source: general}
  earbuds: {is: [headphones], source: general}
  speaker: {lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  multimeter: {is: [tool], source: general}
  voltage tester: {is: [tool], source: general}
  brick separator: {is: [tool], source: general}
  crowbar: {is: [tool], source: general}
  mallet: {is: [tool], lacks: [sharp], source: general}
  hook: {lacks: [edible, drinkable], source: general}
  bait: {lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  fishing bait: {same: [bait], source: general}
  live bait: {is: [bait], source: general}
  worms: {is: [bait], source: general}
  earthworms: {is: [worms], source: general}
  nightcrawlers: {is: [worms], source: general}
  mealworms: {is: [bait], source: general}
  maggots: {is: [bait], source: general}
  lure: {is: [bait], has: [sharp], source: general}
  fishing lure: {is: [lure], source: general}
  hand mixer: {is: [kitchen tool], source: general}
  stir stick: {is: [kitchen tool], source: general}
  paintbrush: {lacks: [edible, drinkable, cutting, cleaning], source: general}
  paint: {is: [craft supply], source: general}
  paint tube: {is: [paint], source: general}
  craft supply: {lacks: [edible, drinkable, cleaning], source: general}
  glitter: {is: [craft supply], lacks: [writing, cutting, sharp], source: general}
  construction paper: {is: [paper, craft supply], source: general}
  pipe cleaners: {is: [craft supply], source: general}
  pom poms: {is: [craft supply], source: general}
  googly eyes: {is: [craft supply], source: general}
  beads: {is: [craft supply], source: general}
  yarn: {is: [craft supply], lacks: [writing, cutting, sharp], source: general}
  stickers: {is: [craft supply], has: [sticky], lacks: [writing, cutting, sharp], source: general}
  modelling clay: {is: [craft supply], lacks: [writing, cutting, sharp], source: general}
  play-doh: {is: [modelling clay], has: [soft], source: general}
  playdough: {is: [modelling clay], source: general}
  hair dryer: {is: [toiletry, heat source], source: general}
  hairdryer: {same: [hair dryer], source: general}
  hair straightener: {is: [toiletry, heat source], source: general}
  flat iron: {same: [hair straightener], source: general}
  curling iron: {is: [toiletry, heat source], source: general}
  nail polish remover: {is: [toiletry], source: general}
  protractor: {is: [office supply], source: general}
  # -- workshop -----------------------------------------------------------------------
  tool: {lacks: [edible, drinkable, writing, cleaning, fragrant, soft], source: general}
  hammer: {is: [tool], lacks: [sharp, cutting], source: general}
  screwdriver: {is: [tool], lacks: [cutting], source: general}
  wrench: {is: [tool], lacks: [sharp, cutting], source: general}
  spanner: {is: [wrench], source: general}
  pliers: {is: [tool], lacks: [sharp], source: general}
  tape measure: {is: [tool], lacks: [sharp, cutting], source: general}
  measuring tape: {same: [tape measure], source: general}
  level: {is: [tool], lacks: [sharp, cutting], source: general}
  spirit level: {is: [level], source: general}
  compass: {is: [office supply], has: [sharp], lacks: [writing], source: general}
  meat thermometer: {is: [thermometer], source: general}
  palette: {is: [craft supply], source: general}
  canvas: {is: [craft supply], lacks: [writing, cutting, sharp], source: general}
  easel: {is: [craft supply], source: general}
  watercolours: {is: [paint], source: general}
  watercolors: {is: [paint], source: general}
  drill: {is: [tool], has: [sharp], source: general}
  chisel: {is: [tool], has: [sharp, cutting], source: general}
  file: {is: [tool], source: general}
  sandpaper: {is: [tool], source: general}
  nail: {is: [tool], has: [sharp], lacks: [cutting], source: general}
  nails: {is: [nail], source: general}
  screw: {is: [tool], has: [sharp], lacks: [cutting], source: general}
  screws: {is: [screw], source: general}
  bolt: {is: [tool], lacks: [sharp, cutting], source: general}
  glasses: {has: [fragile], lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  phone: {has: [fragile], lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  remote: {lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  tv remote: {is: [remote], source: general}
  vacuum: {is: [cleaning supply], lacks: [edible, drinkable, writing, cutting], source: general}
  vacuum cleaner: {is: [vacuum], source: general}
  hand vacuum: {is: [vacuum], source: general}
  handheld vacuum: {is: [vacuum], source: general}
  dustbuster: {is: [hand vacuum], source: general}
  dustpan: {is: [cleaning supply], source: general}
  makeup remover: {is: [toiletry], has: [cleaning], source: general}
  makeup remover wipes: {is: [makeup remover, wipes], source: general}
  micellar water: {is: [makeup remover], lacks: [drinkable], source: general}
  cleansing wipes: {is: [makeup remover wipes], source: general}
  pacifier: {is: [baby supply], lacks: [edible, drinkable, writing, cutting], source: general}
  dummy: {same: [pacifier], source: general}
  baby supply: {lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  diaper: {is: [baby supply], lacks: [sharp, fragrant], source: general}
  diapers: {is: [diaper], source: general}
  nappy: {same: [diaper], source: general}
  nappies: {is: [diaper], source: general}
  diaper cream: {is: [ointment], lacks: [edible, fragrant], source: general}
  nappy cream: {same: [diaper cream], source: general}
  rash cream: {is: [ointment], source: general}
  baby powder: {is: [toiletry, baby supply], has: [fragrant, soft], source: general}
  formula: {is: [milk], has: [edible], source: general}  # a baby's food as well as its drink
  baby formula: {is: [formula], source: general}
  cleanser: {is: [toiletry], has: [cleaning], source: general}
  face wash: {is: [cleanser], source: general}
  face cleanser: {is: [cleanser], source: general}
  facial cleanser: {is: [cleanser], source: general}
  stain remover: {is: [cleaning supply], source: general}
  puncture patches: {is: [tool], lacks: [edible, drinkable, writing, cutting], source: general}
  patch kit: {same: [puncture patches], source: general}
  puncture repair kit: {same: [puncture patches], source: general}
  tyre lever: {is: [tool], lacks: [edible, drinkable, writing, cutting], source: general}
  tire lever: {same: [tyre lever], source: general}
  inner tube: {lacks: [edible, drinkable, writing, cutting], source: general}
  multi-tool: {is: [tool], has: [sharp], source: general}
  keys: {lacks: [edible, drinkable, writing, cutting, cleaning], source: general}
  wallet: {lacks: [edible, drinkable, writing, cutting], source: general}
  light bulb: {has: [fragile], lacks: [edible, drinkable, writing, cutting], source: general}
  egg carton: {is: [carton], source: general}
  # -- lab glassware: containers ---------------------------------------------------------
  glassware: {has: [fragile], lacks: [edible, drinkable, writing, cutting], source: general}
  pipette: {is: [glassware], source: general}
  beaker: {is: [container, glassware], has: [fragile], source: general}
  erlenmeyer flask: {is: [flask, glassware], has: [fragile], source: general}
  test tube: {is: [container, glassware], has: [fragile], source: general}
  graduated cylinder: {is: [container, glassware], source: general}
  measuring cylinder: {same: [graduated cylinder], source: general}
  conical flask: {same: [erlenmeyer flask], source: general}
  volumetric flask: {is: [flask, glassware], source: general}
  round-bottom flask: {is: [flask, glassware], source: general}
  florence flask: {is: [flask, glassware], source: general}
  watch glass: {is: [glassware], source: general}
  lab glassware: {is: [glassware], source: general}
  petri dish: {is: [container], source: general}
  measuring jug: {is: [jug], source: general}

brands:
  coca-cola: {is: [coke], source: general}
  coca cola: {is: [coke], source: general}
  pepsi: {is: [cola], source: general}
  diet coke: {is: [diet cola], source: general}
  coke zero: {is: [diet cola], source: general}
  pepsi max: {is: [diet cola], source: general}
  diet pepsi: {is: [diet cola], source: general}
  dr pepper: {is: [soda], has: [caffeinated], source: general}
  mountain dew: {is: [soda], has: [caffeinated], source: general}
  fanta: {is: [orange soda], source: general}
  sprite: {is: [lemon-lime soda], source: general}
  7up: {is: [lemon-lime soda], source: general}
  7 up: {is: [lemon-lime soda], source: general}
  schweppes: {is: [soda], source: general}
  canada dry: {is: [ginger ale], source: general}
  irn-bru: {is: [soda], has: [caffeinated], source: general}
  red bull: {is: [energy drink], source: general}
  monster: {is: [energy drink], source: general}
  rockstar: {is: [energy drink], source: general}
  relentless: {is: [energy drink], source: general}
  lucozade: {is: [sports drink], source: general}
  gatorade: {is: [sports drink], source: general}
  powerade: {is: [sports drink], source: general}
  evian: {is: [still water], source: general}
  volvic: {is: [still water], source: general}
  dasani: {is: [still water], source: general}
  aquafina: {is: [still water], source: general}
  perrier: {is: [sparkling water], source: general}
  san pellegrino: {is: [sparkling water], source: general}
  la croix: {is: [sparkling water], source: general}
  tropicana: {is: [orange juice], source: general}
  innocent: {is: [smoothie], source: general}
  capri sun: {is: [juice], source: general}
  snapple: {is: [iced tea], source: general}
  lipton: {is: [tea], source: general}
  twinings: {is: [tea], source: general}
  kinder: {is: [chocolate bar], source: general}
  kinder bueno: {is: [chocolate bar], source: general}
  nescafe: {is: [coffee], source: general}
  nespresso: {is: [coffee], source: general}
  starbucks: {is: [coffee], source: general}
  lavazza: {is: [coffee], source: general}
  heineken: {is: [lager], source: general}
  bud light: {is: [light beer], source: general}
  coors: {is: [lager], source: general}
  coors light: {is: [light beer], source: general}
  miller lite: {is: [light beer], source: general}
  michelob ultra: {is: [light beer], source: general}
  modelo: {is: [lager], source: general}
  peroni: {is: [lager], source: general}
  carlsberg: {is: [lager], source: general}
  asahi: {is: [lager], source: general}
  blue moon: {is: [beer], source: general}
  white claw: {is: [hard seltzer], source: general}
  budweiser: {is: [lager], source: general}
  corona: {is: [lager], source: general}
  guinness: {is: [beer], source: general}
  stella artois: {is: [lager], source: general}
  tabasco: {is: [hot sauce], source: general}
  cholula: {is: [hot sauce], source: general}
  frank's: {is: [hot sauce], source: general}
  heinz: {is: [ketchup], source: general}
  sweet baby ray's: {is: [barbecue sauce], source: general}
  mccormick: {is: [spice], source: general}
  chanel: {is: [perfume], source: general}
  jo malone: {is: [perfume], source: general}
  elnett: {is: [hairspray], source: general}
  maybelline: {is: [makeup], source: general}
  revlon: {is: [makeup], source: general}
  airpods: {is: [earbuds], source: general}
  kindle: {is: [e-reader], source: general}
  hellmann's: {is: [mayonnaise], source: general}
  nutella: {is: [chocolate spread], has: [sweet], source: general}
  coffee-mate: {is: [creamer], has: [sweet], source: general}
  pringles: {is: [crisps], source: general}
  lay's: {is: [crisps], source: general}
  walkers: {is: [crisps], source: general}
  doritos: {is: [tortilla chips], source: general}
  cheetos: {is: [snack], has: [salty], source: general}
  takis: {is: [tortilla chips], has: [spicy], source: general}
  kitkat: {is: [chocolate bar], source: general}
  kit kat: {is: [chocolate bar], source: general}
  snickers: {is: [chocolate bar], source: general}
  mars: {is: [chocolate bar], source: general}
  twix: {is: [chocolate bar], source: general}
  milka: {is: [chocolate], source: general}
  cadbury: {is: [chocolate], source: general}
  toblerone: {is: [chocolate bar], source: general}
  hershey's: {is: [chocolate], source: general}
  m&m's: {is: [chocolate], source: general}
  haribo: {is: [sweets], source: general}
  skittles: {is: [sweets], source: general}
  oreo: {is: [cookie], source: general}
  oreos: {is: [cookie], source: general}
  kellogg's: {is: [cereal], source: general}
  sharpie: {is: [permanent marker], source: general}
  bic: {is: [ballpoint pen], source: general}
  stabilo: {is: [highlighter], source: general}
  staedtler: {is: [pencil], source: general}
  post-it notes: {is: [sticky notes], source: general}
  pritt: {is: [glue stick], source: general}
  sellotape: {is: [tape], source: general}
  scotch tape: {is: [tape], source: general}
  stanley: {is: [utility knife], source: general}
  x-acto: {is: [craft knife], source: general}
  gillette: {is: [razor], source: general}
  kleenex: {is: [tissue], source: general}
  bounty: {is: [paper towel], source: general}
  dettol: {is: [cleaning spray], source: general}
  fairy: {is: [dish soap], source: general}
  dove: {is: [soap], source: general}
  purell: {is: [hand sanitizer], source: general}
  colgate: {is: [toothpaste], source: general}
  oral-b: {is: [toothbrush], source: general}
  listerine: {is: [mouthwash], source: general}
  nivea: {is: [lotion], source: general}
  vaseline: {is: [lotion], source: general}
  pyrex: {is: [container], source: general}
  wd-40: {is: [lubricant], source: general}
  3-in-one: {is: [lubricant], source: general}
  advil: {is: [ibuprofen], source: general}
  motrin: {is: [ibuprofen], source: general}
  nurofen: {is: [ibuprofen], source: general}
  tylenol: {is: [acetaminophen], source: general}
  panadol: {is: [paracetamol], source: general}
  bayer: {is: [aspirin], source: general}
  tums: {is: [antacid], source: general}
  rennie: {is: [antacid], source: general}
  pepto-bismol: {is: [stomach medicine], source: general}
  claritin: {is: [antihistamine], source: general}
  zyrtec: {is: [antihistamine], source: general}
  benadryl: {is: [antihistamine], source: general}
  sudafed: {is: [decongestant], source: general}
  nyquil: {is: [cold medicine], source: general}
  dayquil: {is: [cold medicine], source: general}
  vicks: {is: [decongestant], source: general}
  band-aid: {is: [adhesive bandage], source: general}
  q-tips: {is: [cotton swab], source: general}
  ace: {is: [elastic bandage], source: general}
  neosporin: {is: [antibiotic ointment], source: general}
  savlon: {is: [antiseptic], source: general}
  duracell: {is: [battery], source: general}
  energizer: {is: [battery], source: general}
  maglite: {is: [flashlight], source: general}
  cetaphil: {is: [lotion], source: general}
  chapstick: {is: [lip balm], source: general}
  crest: {is: [toothpaste], source: general}
  aquafresh: {is: [toothpaste], source: general}
  sensodyne: {is: [toothpaste], source: general}
  head & shoulders: {is: [shampoo], source: general}
  pantene: {is: [shampoo], source: general}
  baileys: {is: [irish cream], source: general}
  smirnoff: {is: [vodka], source: general}
  absolut: {is: [vodka], source: general}
  bacardi: {is: [rum], source: general}
  captain morgan: {is: [rum], source: general}
  malibu: {is: [rum], has: [sweet], source: general}
  patron: {is: [tequila], source: general}
  jose cuervo: {is: [tequila], source: general}
  hennessy: {is: [cognac], source: general}
  grey goose: {is: [vodka], source: general}
  bombay sapphire: {is: [gin], source: general}
  hendrick's: {is: [gin], source: general}
  johnnie walker: {is: [scotch], source: general}
  jim beam: {is: [bourbon], source: general}
  maker's mark: {is: [bourbon], source: general}
  kahlua: {is: [liqueur], source: general}
  jagermeister: {is: [liqueur], source: general}
  aperol: {is: [liqueur], has: [bitter], source: general}
  campari: {is: [liqueur], has: [bitter], source: general}
  angostura: {is: [bitters], source: general}
  martini: {is: [vermouth], source: general}
  jack daniel's: {is: [whiskey], source: general}
  jameson: {is: [whiskey], source: general}
  gordon's: {is: [gin], source: general}
  tanqueray: {is: [gin], source: general}
  ocean spray: {is: [cranberry juice], source: general}
  kikkoman: {is: [soy sauce], source: general}
  french's: {is: [mustard], source: general}
  grey poupon: {is: [mustard], source: general}
  texas instruments: {is: [calculator], source: general}
  casio: {is: [calculator], source: general}
  swingline: {is: [stapler], source: general}
  pampers: {is: [diaper], source: general}
  huggies: {is: [diaper], source: general}
  desitin: {is: [diaper cream], source: general}
  sudocrem: {is: [diaper cream], source: general}
  splenda: {is: [sweetener], source: general}
  keurig: {is: [coffee maker], source: general}
  maruchan: {is: [instant noodles], source: general}
  cup noodles: {is: [instant noodles], source: general}
  miracle-gro: {is: [plant food], source: general}
  bengay: {is: [muscle rub], source: general}
  icy hot: {is: [muscle rub], source: general}
  cheerios: {is: [cereal], source: general}

# materials: name -> the materials it is a kind of ("anything made of clay" fits terracotta).
materials:
  clay: {source: general}
  ceramic: {is: [clay], source: general}
  terracotta: {is: [clay], source: general}
  earthenware: {is: [ceramic], source: general}
  stoneware: {is: [ceramic], source: general}
  porcelain: {is: [ceramic], source: general}
  china: {is: [porcelain], source: general}
  wood: {source: general}
  oak: {is: [wood], source: general}
  pine: {is: [wood], source: general}
  beech: {is: [wood], source: general}
  birch: {is: [wood], source: general}
  teak: {is: [wood], source: general}
  cedar: {is: [wood], source: general}
  mahogany: {is: [wood], source: general}
  bamboo: {is: [wood], source: general}  # a grass, but sold and used as wood
  olive wood: {is: [wood], source: general}
  acacia: {is: [wood], source: general}
  plywood: {is: [wood], source: general}
  metal: {source: general}
  steel: {is: [metal], source: general}
  stainless steel: {is: [steel], source: general}
  iron: {is: [metal], source: general}
  cast iron: {is: [iron], source: general}
  aluminium: {is: [metal], source: general}
  aluminum: {is: [aluminium], source: general}
  copper: {is: [metal], source: general}
  brass: {is: [metal], source: general}
  bronze: {is: [metal], source: general}
  tin: {is: [metal], source: general}
  chrome: {is: [metal], source: general}
  silver: {is: [metal], source: general}
  gold: {is: [metal], source: general}
  pewter: {is: [metal], source: general}
  enamel: {is: [metal], source: general}  # enamelware is enamel-coated steel
  plastic: {source: general}
  acrylic: {is: [plastic], source: general}
  melamine: {is: [plastic], source: general}
  polypropylene: {is: [plastic], source: general}
  silicone: {is: [rubber], source: general}
  rubber: {source: general}
  glass: {source: general}
  crystal: {is: [glass], source: general}
  pyrex: {is: [glass], source: general}
  fabric: {source: general}
  cloth: {is: [fabric], source: general}
  cotton: {is: [fabric], source: general}
  linen: {is: [fabric], source: general}
  wool: {is: [fabric], source: general}
  silk: {is: [fabric], source: general}
  polyester: {is: [fabric], source: general}
  nylon: {is: [fabric], source: general}
  denim: {is: [cotton], source: general}
  muslin: {is: [cotton], source: general}
  felt: {is: [fabric], source: general}
  fleece: {is: [fabric], source: general}
  velvet: {is: [fabric], source: general}
  canvas: {is: [fabric], source: general}
  leather: {source: general}
  suede: {is: [leather], source: general}
  paper: {source: general}
  cardboard: {is: [paper], source: general}
  card: {is: [paper], source: general}
  stone: {source: general}
  marble: {is: [stone], source: general}
  granite: {is: [stone], source: general}
  slate: {is: [stone], source: general}
