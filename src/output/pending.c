/* pending.c - a mutex-guarded list of the temporary outputs under way (see pending.h). */
#include "output/pending.h"

#include <dirent.h> /* opendir: emptying a hidden frame directory */
#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct Entry {
    int id;
    PendingKind kind;
    struct Entry *next;
    char path[]; /* NUL-terminated */
} Entry;

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static Entry *newest; /* the list, newest first */
static int last_id;

int pending_add(const char *path, PendingKind kind)
{
    size_t n = strlen(path) + 1;
    Entry *e = malloc(sizeof *e + n);
    if (!e)
        return -ENOMEM;
    memcpy(e->path, path, n);
    e->kind = kind;
    e->id = ++last_id;
    e->next = newest;
    newest = e;
    return e->id;
}


void pending_forget(int id)
{
    if (id <= 0)
        return;
    pthread_mutex_lock(&lock);
    for (Entry **p = &newest; *p; p = &(*p)->next) {
        if ((*p)->id != id)
            continue;
        Entry *e = *p;
        *p = e->next;
        free(e);
        break;
    }
    pthread_mutex_unlock(&lock);
}

void pending_lock(void)
{
    pthread_mutex_lock(&lock);
}

void pending_unlock(void)
{
    pthread_mutex_unlock(&lock);
}

/* Unlink every entry directly inside dir, then remove dir. */
static void remove_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (d) {
        char name[8192];
        for (struct dirent *de; (de = readdir(d));) {
            if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, ".."))
                continue;
            snprintf(name, sizeof name, "%s/%s", dir, de->d_name);
            unlink(name);
        }
        closedir(d);
    }
    rmdir(dir);
}

void pending_remove_all_and_hold(void)
{
    pthread_mutex_lock(&lock);
    for (Entry *e = newest; e; e = e->next) {
        if (e->kind == PENDING_DIR)
            remove_dir(e->path);
        else
            unlink(e->path);
    }
}
