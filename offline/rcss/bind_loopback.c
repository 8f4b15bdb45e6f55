/* rcss-dribble's loopback bind shim (LD_PRELOAD).
 *
 * rcssserver binds its ports (6000, 6001, 6002 and one socket per client) on INADDR_ANY and
 * has no option to listen on one address. Preloaded, this library replaces bind(): an IPv4
 * bind to 0.0.0.0 becomes a bind to 127.0.0.1, and an IPv6 bind to :: becomes ::1. Every other
 * bind goes through unchanged. Built by `python -m offline.rcss build` (or by the tests):
 *
 *     gcc -O2 -shared -fPIC -o libbind_loopback.so bind_loopback.c -ldl
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <netinet/in.h>
#include <string.h>
#include <sys/socket.h>

typedef int (*bind_fn)(int, const struct sockaddr *, socklen_t);

static bind_fn next_bind(void)
{
    static bind_fn fn = NULL;
    if (fn == NULL)
        fn = (bind_fn)dlsym(RTLD_NEXT, "bind");
    return fn;
}

int bind(int fd, const struct sockaddr *addr, socklen_t len)
{
    bind_fn real = next_bind();
    if (real == NULL) {
        errno = ENOSYS;
        return -1;
    }
    if (addr != NULL && addr->sa_family == AF_INET && len >= (socklen_t)sizeof(struct sockaddr_in)) {
        struct sockaddr_in v4;
        memcpy(&v4, addr, sizeof v4);
        if (v4.sin_addr.s_addr == htonl(INADDR_ANY)) {
            v4.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
            return real(fd, (const struct sockaddr *)&v4, sizeof v4);
        }
    } else if (addr != NULL && addr->sa_family == AF_INET6
               && len >= (socklen_t)sizeof(struct sockaddr_in6)) {
        struct sockaddr_in6 v6;
        memcpy(&v6, addr, sizeof v6);
        if (memcmp(&v6.sin6_addr, &in6addr_any, sizeof v6.sin6_addr) == 0) {
            v6.sin6_addr = in6addr_loopback;
            return real(fd, (const struct sockaddr *)&v6, sizeof v6);
        }
    }
    return real(fd, addr, len);
}
