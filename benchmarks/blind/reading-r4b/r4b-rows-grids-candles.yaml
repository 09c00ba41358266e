name: r4b-rows-grids-candles
batch: "reading-r4b"
style: "rows-grids"
description: >
  Down the middle of the dining table runs a line of seven tea lights in glass
  holders. Going left to right the holders are clear, clear, amber, clear, amber,
  clear, clear. The second and the sixth tea lights have burnt out. Behind that line
  there's a row of three tall taper candles in brass candlesticks: white, white, and
  a black one at the right-hand end.
requests:
  - text: a tea light that still works
    targets: [tealight-1, tealight-3, tealight-4, tealight-5, tealight-7]
  - text: the third holder from the left
    targets: [holder-3]
  - text: an amber holder
    targets: [holder-3, holder-5]
  - text: the black candle
    targets: [taper-3]
  - text: a white taper
    targets: [taper-1, taper-2]
  - text: the burnt-out one in the second holder
    targets: [tealight-2]
  - text: the fifth tea light
    targets: [tealight-5]
objects:
  - {id: holder-1, category: candle holder, material: glass, color: clear, position: [-0.45, 0.40, 0.03]}
  - {id: tealight-1, category: tea light, in: holder-1, position: [-0.45, 0.40, 0.035]}
  - {id: holder-2, category: candle holder, material: glass, color: clear, position: [-0.3, 0.40, 0.03]}
  - {id: tealight-2, category: tea light, state: burnt out, in: holder-2, position: [-0.3, 0.40, 0.035]}
  - {id: holder-3, category: candle holder, material: glass, color: amber, position: [-0.15, 0.40, 0.03]}
  - {id: tealight-3, category: tea light, in: holder-3, position: [-0.15, 0.40, 0.035]}
  - {id: holder-4, category: candle holder, material: glass, color: clear, position: [-0.0, 0.40, 0.03]}
  - {id: tealight-4, category: tea light, in: holder-4, position: [-0.0, 0.40, 0.035]}
  - {id: holder-5, category: candle holder, material: glass, color: amber, position: [0.15, 0.40, 0.03]}
  - {id: tealight-5, category: tea light, in: holder-5, position: [0.15, 0.40, 0.035]}
  - {id: holder-6, category: candle holder, material: glass, color: clear, position: [0.3, 0.40, 0.03]}
  - {id: tealight-6, category: tea light, state: burnt out, in: holder-6, position: [0.3, 0.40, 0.035]}
  - {id: holder-7, category: candle holder, material: glass, color: clear, position: [0.45, 0.40, 0.03]}
  - {id: tealight-7, category: tea light, in: holder-7, position: [0.45, 0.40, 0.035]}
  - {id: stick-1, category: candlestick, material: brass, position: [-0.30, 0.60, 0.06]}
  - {id: taper-1, category: candle, kind: taper, height: tall, color: white, in: stick-1, position: [-0.30, 0.60, 0.22]}
  - {id: stick-2, category: candlestick, material: brass, position: [0.0, 0.60, 0.06]}
  - {id: taper-2, category: candle, kind: taper, height: tall, color: white, in: stick-2, position: [0.0, 0.60, 0.22]}
  - {id: stick-3, category: candlestick, material: brass, position: [0.30, 0.60, 0.06]}
  - {id: taper-3, category: candle, kind: taper, height: tall, color: black, in: stick-3, position: [0.30, 0.60, 0.22]}
