#include "progress.h"
#include <stdio.h>
#include <time.h>
#include <unistd.h>
#include "common.h"

void ms_progress_start(ms_progress *p, int want, long total)
{
    p->on = want && isatty(2);
    p->shown = 0;
    p->t0 = p->last = ms_now();
    p->total = total;
    p->done = 0;
    p->fea = 0;
    p->prepared = 0;
    p->tprep = p->prep_t0 = 0;
    p->fea_phase = NULL;
    p->ahead_n = p->ahead_done = p->ahead_workers = 0;
    p->ticking = 0;
    pthread_mutex_init(&p->lock, NULL);
}

static void draw(ms_progress *p);

static void *tick(void *arg)
{
    ms_progress *p = arg;
    for (;;) {
        struct timespec ts = {0, 200000000};
        nanosleep(&ts, NULL);
        pthread_mutex_lock(&p->lock);
        int go = p->fea_phase != NULL || p->ahead_n > 0;
        if (go) draw(p);
        pthread_mutex_unlock(&p->lock);
        if (!go) return NULL;
    }
}

/* The thread that redraws the line while an FEA solve runs: started, or
 * ended (it ends by itself once nothing runs). */
static void ticker(ms_progress *p, int on)
{
    if (on && !p->ticking) p->ticking = !pthread_create(&p->ticker, NULL, tick, p);
    else if (!on && p->ticking) { pthread_join(p->ticker, NULL); p->ticking = 0; }
}

void ms_progress_fea(ms_progress *p, const char *phase)
{
    if (!p->on) return;
    pthread_mutex_lock(&p->lock);
    p->fea_phase = phase;
    p->last = 0;                 /* redraw now (after the first second) */
    draw(p);
    pthread_mutex_unlock(&p->lock);
    ticker(p, phase != NULL);
}

void ms_progress_ahead(ms_progress *p, int done, int n, int workers)
{
    if (!p->on) return;
    pthread_mutex_lock(&p->lock);
    p->ahead_n = n, p->ahead_done = done, p->ahead_workers = workers;
    p->last = 0;
    draw(p);
    pthread_mutex_unlock(&p->lock);
    ticker(p, n > 0);
}

void ms_progress_update(ms_progress *p)
{
    if (!p->on) return;
    pthread_mutex_lock(&p->lock);
    draw(p);
    pthread_mutex_unlock(&p->lock);
}

static void draw(ms_progress *p)
{
    double now = ms_now(), el = now - p->t0;
    if (el < 1.0 || now - p->last < 0.1) return;
    p->last = now;
    long done = p->done, nfea = p->fea;   /* each read once (atomic) */
    char left[48] = "";
    if (done > 0 && done < p->total) {
        double l = el * (double)(p->total - done) / (double)done;
        snprintf(left, sizeof left, l < 10 ? ", %.1f s left" : ", %.0f s left", l);
    }
    char fea[96] = "";
    if (p->ahead_n > 0) {
        fprintf(stderr, "\rmsspice: FEA of %d models in %d worker processes, %d done, %.1f s\033[K", p->ahead_n,
                p->ahead_workers, p->ahead_done, el);
        fflush(stderr);
        p->shown = 1;
        return;
    }
    if (p->fea_phase || (nfea && p->prepared < p->total && !done)) {
        /* the FEA phase: the variant whose tables are being made, and the
         * time left at the mean of those made so far (an upper bound: a later
         * variant may find its tables made) */
        left[0] = 0;
        if (p->prepared > 0) {
            double l = p->tprep / (double)p->prepared * (double)(p->total - p->prepared) - (now - p->prep_t0);
            snprintf(left, sizeof left, ", at most %.0f s left", l > 0 ? l : 0);
        }
        char solve[64] = "";
        if (p->fea_phase) snprintf(solve, sizeof solve, " (solve %ld: %s)", nfea + 1, p->fea_phase);
        fprintf(stderr, "\rmsspice: FEA of variant %ld/%ld%s, %.1f s%s\033[K", p->prepared + 1, p->total, solve, el, left);
        fflush(stderr);
        p->shown = 1;
        return;
    }
    if (nfea) snprintf(fea, sizeof fea, ", %ld FEA solve%s", nfea, nfea == 1 ? "" : "s");
    fprintf(stderr, "\rmsspice: %ld/%ld variant%s%s, %.1f s%s\033[K", done, p->total, p->total == 1 ? "" : "s", fea, el, left);
    fflush(stderr);
    p->shown = 1;
}

void ms_progress_prep_begin(ms_progress *p) { p->prep_t0 = ms_now(); }

void ms_progress_prep_end(ms_progress *p)
{
    pthread_mutex_lock(&p->lock);
    p->tprep += ms_now() - p->prep_t0;
    p->prepared++;
    pthread_mutex_unlock(&p->lock);
}

void ms_progress_end(ms_progress *p)
{
    if (p->ticking) { ms_progress_fea(p, NULL); }
    if (p->shown) { fputs("\r\033[K", stderr); fflush(stderr); }
    p->shown = 0;
    p->on = 0;
}
