# bound gait (MIT Cheetah table): legs FR, FL, HR, HL; stance of leg i starts at segment
# offsets[i] and lasts durations[i] of the cycle's segments.
name: bound
segments: 10
segment_duration: 0.03
offsets: [5, 5, 0, 0]
durations: [4, 4, 4, 4]
