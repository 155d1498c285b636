// The shim between msspice's C searches and pagmo's algorithms (see pagmo.h): msspice-pagmo.so.
#include "pagmo.h"
#include <cstring>
#include <new>
#include <random>
#include <stdexcept>
#include <vector>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/generic.hpp>
#include <pagmo/utils/multi_objective.hpp>

namespace {

struct stopped : std::exception {};

// Where the points go: the caller's batch, or (while a generation of an
// algorithm without a batch evaluator is being recorded) a list, or (when
// it is replayed) the list's answers.
struct evaluator {
    int nv = 0, nobj = 0;
    ms_pg_batch batch = nullptr;
    void *ctx = nullptr;
    bool recording = false;
    std::vector<double> rec_x, rec_f;  // the recorded generation's points, then their values
    size_t next = 0;                   // the replay's next recorded point

    std::vector<double> run(const std::vector<double> &x)
    {
        int n = (int)(x.size() / (size_t)nv);
        std::vector<double> f((size_t)n * (size_t)nobj);
        if (n && batch(ctx, n, x.data(), f.data())) throw stopped();
        return f;
    }
    std::vector<double> one(const std::vector<double> &x)
    {
        if (recording) {  // the value is not used: the generation is replayed with the real ones
            rec_x.insert(rec_x.end(), x.begin(), x.end());
            return std::vector<double>((size_t)nobj, 0.0);
        }
        if (next < rec_x.size() / (size_t)nv &&
            !std::memcmp(&rec_x[next * (size_t)nv], x.data(), sizeof(double) * (size_t)nv)) {
            std::vector<double> f(rec_f.begin() + (long)(next * (size_t)nobj),
                                  rec_f.begin() + (long)((next + 1) * (size_t)nobj));
            next++;
            return f;
        }
        return run(x);  // not the recorded point (never expected): evaluated alone
    }
};

struct udp {
    evaluator *ev = nullptr;
    std::vector<double> lo, hi;
    pagmo::vector_double fitness(const pagmo::vector_double &x) const { return ev->one(x); }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lo, hi}; }
    pagmo::vector_double::size_type get_nobj() const { return (pagmo::vector_double::size_type)ev->nobj; }
};

struct udbfe {
    evaluator *ev = nullptr;
    pagmo::vector_double operator()(const pagmo::problem &, const pagmo::vector_double &x) const { return ev->run(x); }
};

} // namespace

extern "C" int ms_pagmo_so_run(int method, int nv, const double *lo, const double *hi, const double *x0, int nobj,
                               int pop, int gen, unsigned seed, ms_pg_batch batch, void *ctx, double *last, char *err,
                               int errlen)
{
    evaluator ev;
    ev.nv = nv, ev.nobj = nobj, ev.batch = batch, ev.ctx = ctx;
    try {
        udp u;
        u.ev = &ev;
        u.lo.assign(lo, lo + nv);
        u.hi.assign(hi, hi + nv);
        pagmo::problem prob{u};
        // the first population, one batch: x0 and pop - 1 points drawn uniformly within the bounds
        std::mt19937 rng(seed);
        std::vector<double> xs;
        if (x0) xs.assign(x0, x0 + nv);
        std::vector<double> rnd = pagmo::batch_random_decision_vector(prob, (size_t)(pop - (x0 ? 1 : 0)), rng);
        xs.insert(xs.end(), rnd.begin(), rnd.end());
        std::vector<double> fs = ev.run(xs);
        pagmo::population P{prob, 0u, seed};
        for (int i = 0; i < pop; i++)
            P.push_back(std::vector<double>(xs.begin() + (long)i * nv, xs.begin() + (long)(i + 1) * nv),
                        std::vector<double>(fs.begin() + (long)i * nobj, fs.begin() + (long)(i + 1) * nobj));
        pagmo::bfe b{udbfe{&ev}};
        if (method == MS_PG_NSGA2 || method == MS_PG_PSO) {
            // pagmo's batch evaluator: each generation's points in one call
            pagmo::algorithm a;
            if (method == MS_PG_NSGA2) {
                pagmo::nsga2 n((unsigned)gen, 0.95, 10., 1. / nv, 50., seed);
                n.set_bfe(b);
                a = pagmo::algorithm{n};
            } else {
                pagmo::pso_gen s((unsigned)gen, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed);
                s.set_bfe(b);
                a = pagmo::algorithm{s};
            }
            P = a.evolve(P);
        } else {
            // no batch evaluator in pagmo: each generation is run twice from the same state (the
            // algorithm's copy draws the same numbers), first to learn its points, which are
            // evaluated as one batch, then with their values. A generation's points depend on the
            // population it starts from, not on each other's values, so the two runs ask the same.
            // The stopping tolerances are 0: every run has its gen generations.
            pagmo::algorithm a;
            if (method == MS_PG_DE) a = pagmo::algorithm{pagmo::de(1u, 0.8, 0.9, 2u, 0., 0., seed)};
            else if (method == MS_PG_SADE) a = pagmo::algorithm{pagmo::sade(1u, 2u, 1u, 0., 0., true, seed)};
            else a = pagmo::algorithm{pagmo::cmaes(1u, -1, -1, -1, -1, 0.5, 0., 0., true, true, seed)};
            for (int g = 0; g < gen; g++) {
                pagmo::algorithm rec{a};
                ev.recording = true;
                ev.rec_x.clear();
                rec.evolve(P);
                ev.recording = false;
                ev.rec_f = ev.run(ev.rec_x);
                ev.next = 0;
                P = a.evolve(P);
            }
        }
        for (size_t i = 0; last && i < P.size() && i < (size_t)pop; i++)
            std::memcpy(last + i * (size_t)nv, P.get_x()[i].data(), sizeof(double) * (size_t)nv);
    } catch (const stopped &) {
        return -1;
    } catch (const std::bad_alloc &) {
        return -3;
    } catch (const std::exception &e) {
        snprintf(err, (size_t)errlen, "%s", e.what());
        return -2;
    }
    return 0;
}

static std::vector<pagmo::vector_double> points(int n, int nobj, const double *f)
{
    std::vector<pagmo::vector_double> pts;
    for (int i = 0; i < n; i++) pts.emplace_back(f + (size_t)i * nobj, f + (size_t)(i + 1) * nobj);
    return pts;
}

extern "C" int ms_pagmo_so_ranks(int n, int nobj, const double *f, int *rank)
{
    try {
        if (n == 1) { rank[0] = 1; return 0; }
        auto r = pagmo::fast_non_dominated_sorting(points(n, nobj, f));
        const auto &fronts = std::get<0>(r);
        for (size_t k = 0; k < fronts.size(); k++)
            for (auto i : fronts[k]) rank[i] = (int)k + 1;
    } catch (const std::exception &) {
        return -1;
    }
    return 0;
}
