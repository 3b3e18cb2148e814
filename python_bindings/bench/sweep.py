    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
T    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
D    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
b    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
y    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
A    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
4    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
4    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
6    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
b    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
y    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
y    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
A    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
B    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
C    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
A    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
B    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
C    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
4    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
D    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
;    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
S    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
`    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
L    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
C    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
;    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
L    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
C    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
T    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
b    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
x    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
I    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
G    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
8    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
5    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
%    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
P    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
;    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
y    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
b    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
/    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
y    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
[    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
4    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
]    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
[    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
6    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
]    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
[    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
3    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
]    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
N    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
A    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
P    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
[    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
]    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
y    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
4    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
y    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
6    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
y    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
3    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
b    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
C    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
L    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
C    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
S    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
y    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
[    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
]    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
+    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
N    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
x    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
L    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
C    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
T    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
b    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
N    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
E    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
R    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
R    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
O    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
R    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
C    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
#    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
O    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
b    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
N    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
b    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
[    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
]    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
;    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
b    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
5    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
9    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
9    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
9    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
7    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
6    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
[    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
]    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
[    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
]    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
/    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
/    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
+    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
5    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
8    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
8    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
8    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
/    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
6    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
x    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
*    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
-    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
/    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
5    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
%    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
x    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
>    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
8    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
;    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
w    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
k    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
*    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
+    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
1    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
%    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
g    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
<    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
5    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
%    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
[    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
b    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
N    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
]    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
[    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
]    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
+    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
'    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
0    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
,    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
p    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
{    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
d    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
/    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
2    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
}    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
h    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
t    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
r    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
v    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
u    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
.    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
c    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
l    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
o    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
s    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
f    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
e    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
=    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
_    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
"    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
:    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
     print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
m    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
a    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
i    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
n    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
(    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
)    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")

    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%), "
          f"runs of {td / a.runs:.2f} s each")
