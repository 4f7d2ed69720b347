;;; e2e.el --- Eglot with the shipped editors/emacs/mgf-eglot.el  -*- lexical-binding: t -*-
;; Started in a part's folder of a Git project, with a user's workspace configuration for another
;; server already set: loading the shipped file keeps that section and adds "mgf"; opening a part
;; starts the server from exec-path through the mode hook, rooted at the top of the checkout, so
;; the part is checked through the scene that includes it; the other part shares the server.
;; Outside a checkout, the project is the nearest folder above with an .mgflint.json.
;; Prints one line per check, PASS at the end, and exits 1 on any failure.
(require 'cl-lib)
(defvar e2e-failures 0)
(defun e2e-check (ok what)
  (princ (format "%s %s\n" (if ok "ok  " "FAIL") what))
  (unless ok (cl-incf e2e-failures)))

(setq-default eglot-workspace-configuration '(:pylsp (:plugins (:jedi (:enabled t)))))
(load (expand-file-name "emacs/mgf-eglot.el" (getenv "EDITORS_DIR")))
(setq eglot-sync-connect t eglot-connect-timeout 10)

(defun e2e-pump ()
  (accept-process-output nil 0.05)
  (when (bound-and-true-p flymake-mode) (flymake-start)))

(defun e2e-wait (pred seconds)
  (let ((deadline (+ (float-time) seconds)) ok)
    (while (and (not (setq ok (funcall pred))) (< (float-time) deadline)) (e2e-pump))
    ok))

(defun e2e-codes ()
  "Sorted CODE@LINE of the buffer's Flymake diagnostics."
  (let (out)
    (dolist (d (flymake-diagnostics))
      (when (string-match "\\[\\(MGF[0-9]+\\)\\]" (flymake-diagnostic-text d))
        (push (format "%s@%d" (match-string 1 (flymake-diagnostic-text d))
                      (line-number-at-pos (flymake-diagnostic-beg d)))
              out)))
    (mapconcat #'identity (sort out #'string<) " ")))

(defun e2e-open (file)
  (find-file file)
  ;; eglot-ensure (from the mode hook) starts the server after the current command; batch mode
  ;; has no command loop, so its post-command hook is run here.
  (run-hooks 'post-command-hook)
  (e2e-wait (lambda () (eglot-current-server)) 15))

(defun e2e-main ()
  (let ((project (directory-file-name (expand-file-name ".." default-directory))))
    (e2e-check (equal (plist-get eglot-workspace-configuration :pylsp)
                      '(:plugins (:jedi (:enabled t))))
               "the user's section for another server is kept")
    (e2e-check (plist-get eglot-workspace-configuration :mgf) "section mgf added")
    (e2e-check (e2e-open "room.mgf") "the mode hook started the server")
    (e2e-check (e2e-wait (lambda () (equal (e2e-codes) "MGF101@10")) 15)
               (format "diagnostics of a part, through its scene: %s" (e2e-codes)))
    (let ((server (eglot-current-server)))
      (e2e-check (equal (directory-file-name (expand-file-name
                                              (project-root (eglot--project server))))
                        project)
                 (format "rooted at the top of the checkout: %s"
                         (project-root (eglot--project server))))
      (e2e-open "desk.mgf")
      (e2e-check (eq (eglot-current-server) server) "the other part shares the server")
      (e2e-check (e2e-wait (lambda () (equal (e2e-codes) "MGF101@10")) 15)
                 (format "diagnostics of the other part: %s" (e2e-codes)))
      (eglot-shutdown server))
    ;; Outside a checkout, the nearest folder with an .mgflint.json is the project.
    (let ((plain (expand-file-name "../../plain/" default-directory)))
      (make-directory (expand-file-name "sub" plain) t)
      (write-region "{}\n" nil (expand-file-name ".mgflint.json" plain))
      (find-file (expand-file-name "sub/lone.mgf" plain))
      (e2e-check (equal (expand-file-name (project-root (project-current))) plain)
                 (format "outside a checkout, the folder of .mgflint.json: %s"
                         (project-root (project-current)))))))

(condition-case err (e2e-main)
  (error (e2e-check nil (format "script error: %S" err))))
(when (= e2e-failures 0) (princ "PASS\n"))
(kill-emacs (if (= e2e-failures 0) 0 1))
