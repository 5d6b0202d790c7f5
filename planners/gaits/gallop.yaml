# gallop gait (MIT Cheetah table): legs FR, FL, HR, HL; stance of leg i starts at segment
# offsets[i] and lasts durations[i] of the cycle's segments.
name: gallop
segments: 10
segment_duration: 0.03
offsets: [0, 2, 7, 9]
durations: [4, 4, 4, 4]
